# Tests of the io concern.
flexarm_add_tests(io SOURCES scenario_errors_test.cpp limits_test.cpp csv_test.cpp
                  DEPENDS flexarm_io)
