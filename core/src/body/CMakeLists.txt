target_sources(egoreach_core PRIVATE
  body_builder.cpp
  body_calibration.cpp
  body_model.cpp
  body_state.cpp
  capsule_batch.cpp
  inside_depth.cpp
  surface_landmarks.cpp
  triangle_batch.cpp
)
egoreach_vectorised_sources(capsule_batch.cpp triangle_batch.cpp)
