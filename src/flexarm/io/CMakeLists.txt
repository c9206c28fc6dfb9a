# Files: scenario files read and checked (YAML), overrides by key path, CSV tables and files that
# appear whole or not at all. It builds the scenario's plain settings and knows no physics beyond
# the checks the model and the trajectory make of them.
flexarm_add_concern(io SOURCES yaml_reader.cpp overrides.cpp scenario_loader.cpp atomic_file.cpp csv.cpp
                    DEPENDS flexarm_model flexarm_trajectory flexarm_shaping yaml-cpp)
