# Tests of core/motion (label core).
egoreach_add_test(test_bvh SOURCES test_bvh.cpp LIBRARIES egoreach::core LABEL core)
