# The studies: manifests, running them, the report's tables.
flexarm_add_concern(studies SOURCES study.cpp modal_tables.cpp paper_values.cpp paper_comparison.cpp DEPENDS flexarm_pipeline flexarm_modal
                    PRIVATE_DEPENDS nlohmann_json::nlohmann_json yaml-cpp)
