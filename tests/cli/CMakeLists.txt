# Test sources of the cli concern: they run the built `flexarm` binary.
flexarm_add_tests(cli SOURCES shaper_command_test.cpp run_command_test.cpp
  robustness_test.cpp sweep_command_test.cpp process_memory_test.cpp
  ${PROJECT_SOURCE_DIR}/src/flexarm/cli/process_memory.cpp
  DEPENDS flexarm_shaping nlohmann_json::nlohmann_json)
target_include_directories(flexarm_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(flexarm_cli_tests flexarm)
