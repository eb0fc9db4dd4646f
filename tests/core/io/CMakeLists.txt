# Tests of core/io (label core).
foreach(unit excerpt text_file atomic_file)
  egoreach_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES egoreach::core LABEL core)
endforeach()
# The seeded mutation fuzzer over the readers of user files: about 60 s of cases.
egoreach_add_test(test_input_fuzz SOURCES test_input_fuzz.cpp LIBRARIES egoreach::core LABEL core)
set_tests_properties(test_input_fuzz PROPERTIES TIMEOUT 300)
