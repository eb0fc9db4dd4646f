# Sources of core/metrics.
target_sources(egoreach_core PRIVATE
  dropout_rule.cpp
  movement_rule.cpp
  position_filter.cpp
  reach_metrics.cpp
  smoothness.cpp
  speed_peaks.cpp
  trajectory_csv.cpp
)
