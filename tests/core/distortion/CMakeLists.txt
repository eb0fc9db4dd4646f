# Tests of core/distortion (label core).
egoreach_add_test(test_distortion SOURCES test_distortion.cpp LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_reach_limit SOURCES test_reach_limit.cpp LIBRARIES egoreach::core LABEL core)
