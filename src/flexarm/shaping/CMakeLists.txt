# Sources of the shaping concern: command (input) shaping, independent of the arm.
flexarm_add_concern(shaping SOURCES
  shaper.cpp
  residual_vibration.cpp
  designs.cpp
  matrix_game.cpp
  shape_samples.cpp
  DEPENDS flexarm_common)
