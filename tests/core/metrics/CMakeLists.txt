# Tests of core/metrics (label core).
foreach(unit movement_rule position_filter reach_metrics smoothness speed_peaks trajectory_csv)
  egoreach_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES egoreach::core LABEL core)
endforeach()
