# The executables. egoreach-cli is the stable command-line interface of SPEC section 8.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/egoreach/version.h @ONLY)

# Headless sessions: the database-backed trial sink and the session wiring (games + db),
# with the JSON writer its progress lines share with egoreach-cli.
add_library(egoreach_session STATIC
  session/database_trial_sink.cpp
  session/trial_details_json.cpp
  session/session_plan.cpp
  session/played_session.cpp
  session/headless_session.cpp
  session/calibration_result.cpp
  session/demo_sessions.cpp
  session/progress_lines.cpp
  session/stoppable_clock.cpp
  session/questionnaire_phase.cpp
  cli/json_writer.cpp
  cli/grip_offset_json.cpp
)
add_library(egoreach::session ALIAS egoreach_session)
target_include_directories(egoreach_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(egoreach_session PUBLIC egoreach::games egoreach::db)
egoreach_target_warnings(egoreach_session)

add_library(egoreach_cli_commands STATIC
  cli/argument_list.cpp
  cli/commands/motion_options.cpp
  cli/commands/distort_command.cpp
  cli/commands/encode_command.cpp
  cli/commands/track_command.cpp
  cli/commands/database_option.cpp
  cli/commands/db_command.cpp
  cli/commands/patients_command.cpp
  cli/commands/export_command.cpp
  cli/commands/export_motion_command.cpp
  cli/commands/demo_command.cpp
  cli/commands/retarget_command.cpp
  cli/commands/staircase_command.cpp
  cli/commands/metrics_command.cpp
  cli/commands/calibration_study_command.cpp
  cli/commands/simulate_session_command.cpp
  cli/commands/instruments_command.cpp
  cli/commands/score_command.cpp
)
add_library(egoreach::cli_commands ALIAS egoreach_cli_commands)
target_include_directories(egoreach_cli_commands
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(egoreach_cli_commands PUBLIC egoreach::core)
target_link_libraries(egoreach_cli_commands PUBLIC egoreach::db)
target_link_libraries(egoreach_cli_commands PUBLIC egoreach::session)
target_link_libraries(egoreach_cli_commands PUBLIC egoreach::report)
egoreach_target_warnings(egoreach_cli_commands)

add_executable(egoreach-cli cli/main.cpp)
target_link_libraries(egoreach-cli PRIVATE egoreach::cli_commands)
egoreach_target_warnings(egoreach-cli)

# The game runner (SPEC section 8): one process per session, in a headset (--xr), a desktop
# window (--desktop) or headless.
find_package(PkgConfig REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
find_package(X11 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
add_executable(egoreach-play
  play/main.cpp
  play/desktop_mode.cpp
  play/glx_binding_of_window.cpp
  play/headset_mode.cpp
)
target_include_directories(egoreach-play PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/play)
target_link_libraries(egoreach-play PRIVATE egoreach::cli_commands egoreach::session
  egoreach::xr egoreach::desktop PkgConfig::EPOXY Qt6::Gui X11::X11)
egoreach_target_warnings(egoreach-play)

# The therapist dashboard (SPEC section 8): Qt Widgets screens of therapist-ui, with the
# English source and its French, German and Italian translations compiled into the
# executable (translations/, Qt Linguist; `cmake --build build --target update_translations`
# refreshes the .ts files from the sources).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets LinguistTools)
add_executable(egoreach dashboard/main.cpp)
target_link_libraries(egoreach PRIVATE egoreach::therapist_ui)
egoreach_target_warnings(egoreach)
set(EGOREACH_TS_FILES
  ${PROJECT_SOURCE_DIR}/translations/egoreach_en.ts
  ${PROJECT_SOURCE_DIR}/translations/egoreach_fr.ts
  ${PROJECT_SOURCE_DIR}/translations/egoreach_de.ts
  ${PROJECT_SOURCE_DIR}/translations/egoreach_it.ts)
qt_add_translations(egoreach
  TS_FILES ${EGOREACH_TS_FILES}
  SOURCES ${EGOREACH_THERAPIST_UI_PATHS} dashboard/main.cpp
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
# egoreach-cli's PDF progress report speaks the dashboard's languages: the same compiled
# translations, under the same resource prefix.
list(TRANSFORM EGOREACH_TS_FILES REPLACE "^.*/([^/]+)\\.ts$" "${CMAKE_CURRENT_BINARY_DIR}/\\1.qm"
  OUTPUT_VARIABLE EGOREACH_QM_FILES)
qt_add_resources(egoreach-cli cli_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${EGOREACH_QM_FILES})
add_dependencies(egoreach-cli egoreach_lrelease)
