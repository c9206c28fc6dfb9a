# Tests of the control concern.
flexarm_add_tests(control SOURCES controller_test.cpp feedback_test.cpp digital_controller_test.cpp
                  DEPENDS flexarm_simulate flexarm_control flexarm_trajectory)
