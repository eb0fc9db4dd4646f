# The therapist dashboard (label ui): Qt Test on the real widgets under Xvfb, on a clinic
# in a temporary SQLite file; the workflow test starts the real egoreach-play process.
add_library(egoreach_ui_test_support STATIC ui_test_support.cpp)
target_include_directories(egoreach_ui_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(egoreach_ui_test_support PUBLIC egoreach::therapist_ui Qt6::Test)
target_compile_definitions(egoreach_ui_test_support PRIVATE
  EGOREACH_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
egoreach_target_warnings(egoreach_ui_test_support)

foreach(unit login patients calibration programs progress kiosk admin accessibility translations
        questionnaires
        workflow sessions export report)
  egoreach_add_test(test_ui_${unit} SOURCES test_ui_${unit}.cpp
    LIBRARIES egoreach_ui_test_support XVFB LABEL ui)
endforeach()
target_compile_definitions(test_ui_export PRIVATE
  EGOREACH_FHIR_VALIDATOR_DIR="${PROJECT_SOURCE_DIR}/tests/db/fhir-validator")
# The dashboard on the PostgreSQL test server (skipped without EGOREACH_TEST_PGSQL).
egoreach_add_test(test_ui_postgresql SOURCES test_ui_postgresql.cpp
  LIBRARIES egoreach_ui_test_support egoreach_db_test_support XVFB LABEL ui)
add_dependencies(test_ui_postgresql egoreach-play)
target_compile_definitions(test_ui_translations PRIVATE
  EGOREACH_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")
foreach(t test_ui_workflow test_ui_calibration test_ui_kiosk test_ui_accessibility
        test_ui_programs test_ui_sessions)
  add_dependencies(${t} egoreach-play)
endforeach()
