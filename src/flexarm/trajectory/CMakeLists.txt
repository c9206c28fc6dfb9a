# Sources of the trajectory concern: tip paths, timing laws and rigid-arm kinematics. It knows
# nothing of the flexible arm; it takes the rigid link lengths as input.
flexarm_add_concern(trajectory SOURCES
  bspline.cpp
  path_inverse_kinematics.cpp
  joint_trajectory.cpp
  kinematics.cpp
  path.cpp
  spec.cpp
  timing.cpp
  trajectory.cpp
  DEPENDS flexarm_common)
