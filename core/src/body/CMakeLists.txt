target_sources(egoreach_core PRIVATE
  body_builder.cpp
  body_calibration.cpp
  body_model.cpp
  body_state.cpp
  surface_landmarks.cpp
)
