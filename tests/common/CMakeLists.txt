# Tests of the common concern: quadrature and the parallel for.
flexarm_add_tests(common SOURCES quadrature_test.cpp parallel_for_test.cpp DEPENDS flexarm_common)
