#Optimised commands : the shortest timing of a scenario's path (or joint moves) under torque,
#deflection, path and residual - vibration limits across a band of first - mode frequencies.
flexarm_add_concern(optimize SOURCES timing_problem.cpp DEPENDS flexarm_pipeline flexarm_io
                        PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
