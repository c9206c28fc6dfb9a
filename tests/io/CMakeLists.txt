# Tests of the io concern.
flexarm_add_tests(io SOURCES scenario_errors_test.cpp limits_test.cpp timeseries_test.cpp
                  number_format_test.cpp
                  DEPENDS flexarm_io)
target_include_directories(flexarm_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
