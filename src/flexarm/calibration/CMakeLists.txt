# Calibration: the forward sensitivities of a run to the scenario's physical parameters, and the
# fit of those parameters to measured data (time series, natural frequencies).
flexarm_add_concern(calibration SOURCES sensitivities.cpp fit.cpp
                    DEPENDS flexarm_pipeline flexarm_io flexarm_simulate
                    PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
