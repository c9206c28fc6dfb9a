# Scenario files, output files.
flexarm_add_concern(io SOURCES yaml_reader.cpp overrides.cpp scenario_loader.cpp atomic_file.cpp timeseries.cpp
                            number_format.cpp
                    PRIVATE_DEPENDS dragonbox::dragonbox
                    DEPENDS flexarm_simulate flexarm_control flexarm_trajectory flexarm_shaping ${FLEXARM_YAML_CPP}
                            Threads::Threads)
