egoreach_add_test(test_closest_point SOURCES test_closest_point.cpp LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_body_model SOURCES test_body_model.cpp LIBRARIES egoreach::core LABEL core)
