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
egoreach_add_test(test_cli_db SOURCES test_cli_db.cpp
  LIBRARIES egoreach::db egoreach_db_test_support LABEL app)
add_dependencies(test_cli_db egoreach-cli)
egoreach_add_test(test_cli_db_safety SOURCES test_cli_db_safety.cpp
  LIBRARIES egoreach::db egoreach_db_test_support LABEL app)
add_dependencies(test_cli_db_safety egoreach-cli egoreach-play egoreach_db_test_worker)
target_compile_definitions(test_cli_db_safety PRIVATE
  EGOREACH_DB_TEST_WORKER="$<TARGET_FILE:egoreach_db_test_worker>")
egoreach_add_test(test_cli_db_fuzz SOURCES test_cli_db_fuzz.cpp
  LIBRARIES egoreach::db egoreach::session egoreach_db_test_support LABEL app)
add_dependencies(test_cli_db_fuzz egoreach-cli)
# The PDF progress report, read back with poppler-utils' pdftotext and pdfinfo.
egoreach_add_test(test_cli_report SOURCES test_cli_report.cpp LIBRARIES egoreach::db LABEL app)
add_dependencies(test_cli_report egoreach-cli)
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
egoreach_add_test(test_cli_track SOURCES test_cli_track.cpp LIBRARIES egoreach::core LABEL app)
add_dependencies(test_cli_track egoreach-cli)

# egoreach-play in a headset and at the desktop (label xr, under Xvfb). The sessions play on
# the build's simulated OpenXR runtime, or on the runtime whose manifest
# EGOREACH_XR_TEST_RUNTIME names (Monado's headless one, for instance).
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
set(EGOREACH_XR_TEST_RUNTIME "" CACHE FILEPATH
  "OpenXR runtime manifest the xr session tests play on (default: the simulated runtime)")
# A test that starts egoreach-play, told the manifest of the runtime its --xr sessions use.
function(egoreach_plays_on_xr_test_runtime test)
  add_dependencies(${test} egoreach-play)
  if(EGOREACH_XR_TEST_RUNTIME)
    target_compile_definitions(${test} PRIVATE
      EGOREACH_XR_RUNTIME_MANIFEST="${EGOREACH_XR_TEST_RUNTIME}")
  elseif(TARGET egoreach_simxr)
    target_compile_definitions(${test} PRIVATE
      EGOREACH_XR_RUNTIME_MANIFEST="${PROJECT_BINARY_DIR}/bin/egoreach-simxr.json")
    add_dependencies(${test} egoreach_simxr)
  endif()
endfunction()
egoreach_add_test(test_play_modes SOURCES test_play_modes.cpp
  LIBRARIES egoreach::db Qt6::Gui LABEL xr XVFB)
egoreach_plays_on_xr_test_runtime(test_play_modes)

# egoreach-play --session: refusals in every mode, progress lines, the stop (under Xvfb for
# the --desktop refusals).
egoreach_add_test(test_play_session SOURCES test_play_session.cpp
  LIBRARIES egoreach::db LABEL app XVFB)
egoreach_plays_on_xr_test_runtime(test_play_session)
egoreach_add_test(test_cli_instruments SOURCES test_cli_instruments.cpp LABEL app)
add_dependencies(test_cli_instruments egoreach-cli)
egoreach_add_test(test_session_plan SOURCES test_session_plan.cpp
  LIBRARIES egoreach::db egoreach::session egoreach_db_test_support LABEL app)
