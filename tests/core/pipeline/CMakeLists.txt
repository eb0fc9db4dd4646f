egoreach_add_test(test_motion_pipeline SOURCES test_motion_pipeline.cpp LIBRARIES egoreach::core LABEL core)
