# Tests of core/tracking (label core).
egoreach_add_test(test_headset_model SOURCES test_headset_model.cpp LIBRARIES egoreach::core
  LABEL core)
