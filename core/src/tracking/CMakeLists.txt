# Sources of core/tracking.
target_sources(egoreach_core PRIVATE
  body_axes.cpp
  calibration_postures.cpp
  calibration_sequence.cpp
  elbow_swivel.cpp
  grip_offset.cpp
  headset_calibration.cpp
  headset_model.cpp
  headset_replay.cpp
  tracking_accuracy.cpp
  upper_body_solver.cpp
)
