# egoreach_add_test(<name> SOURCES <files...> LIBRARIES <targets...> LABEL <module> [XVFB])
#
# One Qt Test executable per unit, registered with CTest under its module label. Tests
# find the real motion-capture fixtures through EGOREACH_MOCAP_DIR (../shared/mocap
# relative to the repository root) and skip with a message when it is absent.
set(EGOREACH_MOCAP_DIR "${PROJECT_SOURCE_DIR}/../shared/mocap" CACHE PATH
  "Folder of the real motion-capture fixtures")

function(egoreach_add_test name)
  cmake_parse_arguments(ARG "XVFB" "LABEL" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bin)
  target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    EGOREACH_MOCAP_DIR="${EGOREACH_MOCAP_DIR}"
    EGOREACH_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  egoreach_target_warnings(${name})
  if(ARG_XVFB)
    add_test(NAME ${name} COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABEL}")
  # The built-in instrument definitions the build copied (instruments/CMakeLists.txt):
  # test executables live in tests/bin, not next to share/.
  set(env "EGOREACH_INSTRUMENTS_DIR=${PROJECT_BINARY_DIR}/share/egoreach/instruments")
  if(NOT ARG_XVFB)
    list(APPEND env "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}")
endfunction()
