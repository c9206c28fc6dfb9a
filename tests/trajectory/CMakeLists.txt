# Test sources of the trajectory concern.
flexarm_add_tests(trajectory SOURCES
  bspline_test.cpp path_distance_test.cpp
  path_inverse_kinematics_test.cpp
  kinematics_test.cpp
  no_allocation_test.cpp
  path_timing_test.cpp
  spec_errors_test.cpp
  trajectory_test.cpp
  DEPENDS flexarm_trajectory)
