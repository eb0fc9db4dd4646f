# Sources of core/distortion.
target_sources(egoreach_core PRIVATE
  distortion.cpp
  reach_limit.cpp
)
