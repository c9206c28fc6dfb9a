# Tests of the run pipeline.
flexarm_add_tests(pipeline SOURCES tracking_study_test.cpp tracking_metrics_test.cpp
                  DEPENDS flexarm_pipeline)
