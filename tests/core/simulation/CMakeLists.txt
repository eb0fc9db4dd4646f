# Tests of core/simulation (label core; also games: the simulated patient plays them).
foreach(unit simulated_patient patient_plays_thesis_task body_dimensions)
  egoreach_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES egoreach::core LABEL core)
  set_tests_properties(test_${unit} PROPERTIES LABELS "core;games")
endforeach()
