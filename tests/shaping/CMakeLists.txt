# Test sources of the shaping concern.
flexarm_add_tests(shaping SOURCES
  shaper_test.cpp
  designs_test.cpp
  specified_insensitivity_test.cpp
  shape_samples_test.cpp
  DEPENDS flexarm_shaping)
