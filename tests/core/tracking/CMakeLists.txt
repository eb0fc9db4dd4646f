# Tests of core/tracking (label core).
egoreach_add_test(test_headset_model SOURCES test_headset_model.cpp LIBRARIES egoreach::core
  LABEL core)
egoreach_add_test(test_elbow_swivel SOURCES test_elbow_swivel.cpp LIBRARIES egoreach::core
  LABEL core)
egoreach_add_test(test_upper_body_solver SOURCES test_upper_body_solver.cpp
  LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_tracking_accuracy SOURCES test_tracking_accuracy.cpp
  LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_headset_calibration SOURCES test_headset_calibration.cpp
  LIBRARIES egoreach::core LABEL core)
egoreach_add_test(test_headset_replay SOURCES test_headset_replay.cpp LIBRARIES egoreach::core
  LABEL core)
egoreach_add_test(test_grip_offset SOURCES test_grip_offset.cpp LIBRARIES egoreach::core
  LABEL core)
egoreach_add_test(test_calibration_sequence SOURCES test_calibration_sequence.cpp
  LIBRARIES egoreach::core LABEL core)
