# Tests of core/calibration (label core).
foreach(unit staircase calibration_run estimators gain_policy)
  egoreach_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES egoreach::core LABEL core)
endforeach()
