# Tests of the game framework and the games (label games).
foreach(unit games_play adaptive_difficulty reach_target session_runner questionnaire_form)
  egoreach_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES egoreach::games LABEL games)
  target_include_directories(test_${unit} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
add_subdirectory(simxr)
add_subdirectory(xr)
add_subdirectory(render)
add_subdirectory(desktop)
