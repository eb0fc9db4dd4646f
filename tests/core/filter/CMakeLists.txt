# Tests of core/filter (label core).
egoreach_add_test(test_one_euro_filter SOURCES test_one_euro_filter.cpp LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_speed_limiter SOURCES test_speed_limiter.cpp LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_tracking_loss_fade SOURCES test_tracking_loss_fade.cpp LIBRARIES egoreach::core LABEL core)
