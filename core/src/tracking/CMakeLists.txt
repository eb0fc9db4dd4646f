# Sources of core/tracking.
target_sources(egoreach_core PRIVATE
  body_axes.cpp
  elbow_swivel.cpp
  headset_model.cpp
  upper_body_solver.cpp
)
