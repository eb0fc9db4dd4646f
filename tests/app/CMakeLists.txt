# Tests of the egoreach-cli commands (label app).
egoreach_add_test(test_cli_staircase SOURCES test_cli_staircase.cpp LABEL app)
add_dependencies(test_cli_staircase egoreach-cli)
egoreach_add_test(test_cli_motion SOURCES test_cli_motion.cpp LIBRARIES egoreach::core LABEL app)
add_dependencies(test_cli_motion egoreach-cli)
# An emulated CPU without AVX2, to run the SSE2 build of the vectorised loops.
find_program(EGOREACH_QEMU_X86_64 qemu-x86_64)
if(EGOREACH_QEMU_X86_64 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_definitions(test_cli_motion PRIVATE
    EGOREACH_QEMU_X86_64="${EGOREACH_QEMU_X86_64}")
endif()
egoreach_add_test(test_cli_db SOURCES test_cli_db.cpp LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_db egoreach-cli)
egoreach_add_test(test_cli_db_safety SOURCES test_cli_db_safety.cpp
  LIBRARIES egoreach::db egoreach_db_test_support LABEL app)
add_dependencies(test_cli_db_safety egoreach-cli egoreach-play egoreach_db_test_worker)
target_compile_definitions(test_cli_db_safety PRIVATE
  EGOREACH_DB_TEST_WORKER="$<TARGET_FILE:egoreach_db_test_worker>")
egoreach_add_test(test_cli_db_fuzz SOURCES test_cli_db_fuzz.cpp
  LIBRARIES egoreach::db egoreach::session egoreach_db_test_support LABEL app)
add_dependencies(test_cli_db_fuzz egoreach-cli)
egoreach_add_test(test_cli_metrics SOURCES test_cli_metrics.cpp LABEL app)
add_dependencies(test_cli_metrics egoreach-cli)
egoreach_add_test(test_cli_simulate_session SOURCES test_cli_simulate_session.cpp
  LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_simulate_session egoreach-cli egoreach-play)
egoreach_add_test(test_cli_calibration_session SOURCES test_cli_calibration_session.cpp
  LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_calibration_session egoreach-cli)
egoreach_add_test(test_cli_encode SOURCES test_cli_encode.cpp LIBRARIES egoreach::core LABEL app)
add_dependencies(test_cli_encode egoreach-cli)
egoreach_add_test(test_cli_export_motion SOURCES test_cli_export_motion.cpp
  LIBRARIES egoreach::db egoreach_motion_test_support LABEL app)
add_dependencies(test_cli_export_motion egoreach-cli)
egoreach_add_test(test_cli_inputs SOURCES test_cli_inputs.cpp LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_inputs egoreach-cli egoreach-play)
egoreach_add_test(test_cli_outputs SOURCES test_cli_outputs.cpp LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_outputs egoreach-cli)
