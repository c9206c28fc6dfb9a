# Tests of the simulate concern.
flexarm_add_tests(simulate SOURCES simulator_test.cpp sundials_operations_test.cpp
                  newton_jacobian_test.cpp DEPENDS flexarm_simulate
                  ${FLEXARM_SUNDIALS})
target_include_directories(flexarm_simulate_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
