# Sources of the command-line tool.
target_sources(flexarm PRIVATE main.cpp installation.cpp run_command.cpp modes_command.cpp
                               shaper_command.cpp reproduce_command.cpp sweep_command.cpp
                               outputs_command.cpp fit_command.cpp optimize_command.cpp)
