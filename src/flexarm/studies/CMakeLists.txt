# The studies: manifests, running them, the report.
flexarm_add_concern(studies SOURCES study.cpp DEPENDS flexarm_pipeline flexarm_modal
                    PRIVATE_DEPENDS nlohmann_json::nlohmann_json ${FLEXARM_YAML_CPP})
target_compile_definitions(flexarm_studies PUBLIC FLEXARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
