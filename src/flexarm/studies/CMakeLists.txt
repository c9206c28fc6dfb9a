# The studies: manifests, running them, their numbers and tables as data (study.json).
flexarm_add_concern(studies SOURCES study.cpp modal_tables.cpp calibration_study.cpp optimize_study.cpp
                    DEPENDS flexarm_pipeline flexarm_calibration flexarm_modal
                    PRIVATE_DEPENDS nlohmann_json::nlohmann_json yaml-cpp)
