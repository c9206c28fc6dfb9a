# Tests of the simulate concern.
flexarm_add_tests(simulate SOURCES simulator_test.cpp sundials_operations_test.cpp
                  newton_jacobian_test.cpp prescribed_test.cpp
                  DEPENDS flexarm_simulate flexarm_command SUNDIALS::cvodes SUNDIALS::nvecserial
                          SUNDIALS::sunmatrixdense)
