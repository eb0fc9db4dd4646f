egoreach_add_test(test_pose SOURCES test_pose.cpp LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_humanoid SOURCES test_humanoid.cpp LIBRARIES egoreach::core LABEL core)
