# Sources of the command-line tool.
target_sources(flexarm PRIVATE main.cpp process_memory.cpp run_command.cpp modes_command.cpp shaper_command.cpp
                               reproduce_command.cpp sweep_command.cpp)
target_link_libraries(flexarm PRIVATE flexarm_pipeline flexarm_modal flexarm_shaping flexarm_studies
                      flexarm_sweep)
target_compile_definitions(flexarm PRIVATE FLEXARM_PYTHON_DIR="${CMAKE_BINARY_DIR}/python")
