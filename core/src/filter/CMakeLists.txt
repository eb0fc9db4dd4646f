# Sources of core/filter.
target_sources(egoreach_core PRIVATE
  one_euro_filter.cpp
  speed_limiter.cpp
  tracking_loss_fade.cpp
)
