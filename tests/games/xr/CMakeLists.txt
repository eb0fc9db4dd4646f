# The headset client (games/xr) on the simulated OpenXR runtime in a headless session (label
# xr): what the runtime's optional devices report reaches the patient's reconstructed body.
if(TARGET egoreach_simxr)
  egoreach_add_test(test_headset_input SOURCES test_headset_input.cpp
    LIBRARIES egoreach::xr LABEL xr)
  target_include_directories(test_headset_input PRIVATE ${PROJECT_SOURCE_DIR}/games
    ${PROJECT_SOURCE_DIR}/tests/core/support)
  target_compile_definitions(test_headset_input PRIVATE
    EGOREACH_SIMXR_MANIFEST="${PROJECT_BINARY_DIR}/bin/egoreach-simxr.json")
  add_dependencies(test_headset_input egoreach_simxr)
endif()
