# Tests of the egoreach-cli commands (label app).
egoreach_add_test(test_cli_staircase SOURCES test_cli_staircase.cpp LABEL app)
add_dependencies(test_cli_staircase egoreach-cli)
egoreach_add_test(test_cli_motion SOURCES test_cli_motion.cpp LIBRARIES egoreach::core LABEL app)
add_dependencies(test_cli_motion egoreach-cli)
egoreach_add_test(test_cli_db SOURCES test_cli_db.cpp LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_db egoreach-cli)
egoreach_add_test(test_cli_metrics SOURCES test_cli_metrics.cpp LABEL app)
add_dependencies(test_cli_metrics egoreach-cli)
egoreach_add_test(test_cli_simulate_session SOURCES test_cli_simulate_session.cpp
  LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_simulate_session egoreach-cli egoreach-play)
egoreach_add_test(test_cli_calibration_session SOURCES test_cli_calibration_session.cpp
  LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_calibration_session egoreach-cli)
