# The studies: manifests, running them, their numbers and tables as data (study.json).
flexarm_add_concern(studies SOURCES study.cpp modal_tables.cpp DEPENDS flexarm_pipeline flexarm_modal
                    PRIVATE_DEPENDS nlohmann_json::nlohmann_json yaml-cpp)
