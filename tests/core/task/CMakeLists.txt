# Tests of core/task (label core; also games: the task machinery of the reaching games).
foreach(unit air_target dwell_timer self_contact thesis_task)
  egoreach_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES egoreach::core LABEL core)
  set_tests_properties(test_${unit} PROPERTIES LABELS "core;games")
endforeach()
