# Test sources of the optimize concern.
flexarm_add_tests(optimize SOURCES timing_problem_test.cpp DEPENDS flexarm_optimize)
