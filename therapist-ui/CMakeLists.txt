# egoreach::therapist_ui: the therapist dashboard's screens (Qt 6 Widgets + Charts) on
# core and db. Games run in their own process (egoreach-play), so this library never links
# games or OpenXR. Areas are folders; the executable egoreach (app/dashboard) wires it and
# owns the translations.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Charts Concurrent)

# egoreach::report: the clinician's progress report (report/: gathering, layout with
# QPdfWriter, export to a file) on core, db and Qt Gui only. It lives with the dashboard
# because it is the dashboard's document and shares its translations and display texts,
# but as its own target without Widgets, so that egoreach-cli links it too.
set(EGOREACH_REPORT_SOURCES
  common/display_text.cpp
  report/jnd_by_sign.cpp
  report/report_model.cpp
  report/report_chart.cpp
  report/report_layout.cpp
  report/report_export.cpp
)
add_library(egoreach_report STATIC ${EGOREACH_REPORT_SOURCES})
add_library(egoreach::report ALIAS egoreach_report)
target_include_directories(egoreach_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_BINARY_DIR}/app/generated)
target_link_libraries(egoreach_report PUBLIC egoreach::core egoreach::db Qt6::Gui)
egoreach_target_warnings(egoreach_report)

set(EGOREACH_THERAPIST_UI_SOURCES
  common/form_errors.cpp
  common/database_probe.cpp
  common/game_process.cpp
  common/labels.cpp
  common/background_work.cpp
  calibration/calibration_page.cpp
  login/login_dialog.cpp
  login/first_run_dialog.cpp
  login/idle_lock.cpp
  login/lock_page.cpp
  patients/patient_list_model.cpp
  patients/patient_filter_model.cpp
  patients/patient_list_page.cpp
  patients/patient_form.cpp
  patients/patient_page.cpp
  programs/program_checks.cpp
  programs/program_page.cpp
  progress/progress_page.cpp
  sessions/trial_table_model.cpp
  sessions/session_page.cpp
  sessions/progress_event.cpp
  sessions/session_monitor.cpp
  admin/audit_log_model.cpp
  admin/admin_page.cpp
  admin/database_location_form.cpp
  admin/restore_backup.cpp
  kiosk/due_questionnaires.cpp
  kiosk/kiosk_page.cpp
  kiosk/kiosk_questionnaire.cpp
  questionnaires/clinic_catalogue.cpp
  questionnaires/instrument_form.cpp
  questionnaires/item_input.cpp
  questionnaires/questionnaires_page.cpp
  questionnaires/score_names.cpp
  main_window.cpp
  settings/dashboard_settings.cpp
  report/export_dialog.cpp
)
set(EGOREACH_THERAPIST_UI_SOURCES ${EGOREACH_THERAPIST_UI_SOURCES} PARENT_SCOPE)
# The translated sources: the dashboard's and the report's.
list(TRANSFORM EGOREACH_THERAPIST_UI_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/
  OUTPUT_VARIABLE EGOREACH_THERAPIST_UI_PATHS)
list(TRANSFORM EGOREACH_REPORT_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/
  OUTPUT_VARIABLE EGOREACH_REPORT_PATHS)
list(APPEND EGOREACH_THERAPIST_UI_PATHS ${EGOREACH_REPORT_PATHS})
set(EGOREACH_THERAPIST_UI_PATHS ${EGOREACH_THERAPIST_UI_PATHS} PARENT_SCOPE)

add_library(egoreach_therapist_ui STATIC ${EGOREACH_THERAPIST_UI_SOURCES})
add_library(egoreach::therapist_ui ALIAS egoreach_therapist_ui)
set_target_properties(egoreach_therapist_ui PROPERTIES AUTOMOC ON)
target_include_directories(egoreach_therapist_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(egoreach_therapist_ui
  PUBLIC egoreach::core egoreach::db egoreach::report Qt6::Widgets Qt6::Charts
  PRIVATE Qt6::Concurrent)
egoreach_target_warnings(egoreach_therapist_ui)
