# Sources of core/tracking.
target_sources(egoreach_core PRIVATE
  body_axes.cpp
  headset_model.cpp
)
