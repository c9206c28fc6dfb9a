# Tests of the calibration: sensitivities against whole-run differences, fits of known arms.
flexarm_add_tests(calibration SOURCES sensitivities_test.cpp fit_test.cpp DEPENDS flexarm_calibration)
