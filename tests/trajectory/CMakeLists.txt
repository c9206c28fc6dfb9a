# Test sources of the trajectory concern.
flexarm_add_tests(trajectory SOURCES
  bspline_test.cpp path_distance_test.cpp
  path_inverse_kinematics_test.cpp
  kinematics_test.cpp
  path_timing_test.cpp
  spec_errors_test.cpp
  trajectory_test.cpp
  DEPENDS flexarm_trajectory)

# The allocation test replaces the global allocation functions, which affects every test in its
# executable: it has one of its own.
flexarm_add_tests(trajectory_allocation SOURCES no_allocation_test.cpp DEPENDS flexarm_trajectory
                  flexarm_counting_allocator)
