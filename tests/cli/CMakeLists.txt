# Test sources of the cli concern: they run the built `flexarm` binary.
flexarm_add_tests(cli SOURCES shaper_command_test.cpp run_command_test.cpp
  robustness_test.cpp sweep_command_test.cpp warnings_test.cpp outputs_command_test.cpp
  fit_command_test.cpp optimize_command_test.cpp
  DEPENDS flexarm_shaping nlohmann_json::nlohmann_json)
add_dependencies(flexarm_cli_tests flexarm)
