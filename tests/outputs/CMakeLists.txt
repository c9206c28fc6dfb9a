# Tests of the declared outputs: what the rows report against closed forms and the rows' own
# kinematics, and the figures built on them.
flexarm_add_tests(outputs SOURCES outputs_test.cpp DEPENDS flexarm_pipeline)
