# Tests of core/ik (label core).
egoreach_add_test(test_limb_ik SOURCES test_limb_ik.cpp LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_limb_pose SOURCES test_limb_pose.cpp LIBRARIES egoreach::core LABEL core)
