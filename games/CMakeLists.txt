# egoreach::games: the game framework and the games, on top of egoreach::core. No database
# (games hand their trials to a TrialSink; app/ wires one to the database), no OpenXR, no
# OpenGL: every game runs headless with a simulated patient. What shows a game has its own
# target: egoreach::render (OpenGL), egoreach::xr (OpenXR), egoreach::desktop (Qt).
add_library(egoreach_games STATIC)
add_library(egoreach::games ALIAS egoreach_games)
target_include_directories(egoreach_games PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(egoreach_games PUBLIC egoreach::core)
set_target_properties(egoreach_games PROPERTIES POSITION_INDEPENDENT_CODE ON)
egoreach_target_warnings(egoreach_games)

target_sources(egoreach_games PRIVATE game_registry.cpp)
foreach(folder framework calibration reaching self_touch)
  add_subdirectory(${folder})
endforeach()
add_subdirectory(simxr)
add_subdirectory(render)
add_subdirectory(xr)
add_subdirectory(desktop)
