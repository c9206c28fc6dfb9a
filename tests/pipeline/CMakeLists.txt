# Tests of the run pipeline.
flexarm_add_tests(pipeline SOURCES tracking_study_test.cpp tracking_metrics_test.cpp start_test.cpp
                  shaping_plan_test.cpp spin_up_test.cpp
                  link_mode_shaping_test.cpp DEPENDS flexarm_pipeline)
