# Tests of core/instruments (label core), on the shipped definitions of instruments/.
foreach(unit instrument_reader scoring catalogue)
  egoreach_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES egoreach::core LABEL core)
  target_compile_definitions(test_${unit} PRIVATE
    EGOREACH_INSTRUMENTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/instruments")
endforeach()
