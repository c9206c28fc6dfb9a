# The run pipeline: scenario -> plan (model, command, controller) -> simulation -> derived rows and
# figures (Result) -> writers.
flexarm_add_concern(pipeline SOURCES plan.cpp input_checks.cpp derive.cpp result.cpp figures.cpp run.cpp tracking_metrics.cpp
                    modes_report.cpp shaper_report.cpp
                    DEPENDS flexarm_io flexarm_command flexarm_simulate flexarm_outputs
                    PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
