# Tests of the control concern.
flexarm_add_tests(control SOURCES controller_test.cpp feedback_test.cpp digital_controller_test.cpp
                  DEPENDS flexarm_simulate flexarm_control flexarm_trajectory)

# The allocation test replaces the global allocation functions, which affects every test in its
# executable: it has one of its own.
flexarm_add_tests(control_allocation SOURCES no_allocation_test.cpp
                  DEPENDS flexarm_command flexarm_control flexarm_trajectory flexarm_counting_allocator)
