# egoreach::core: the motion engine. Pure C++20 with GLM and Eigen: no Qt, no OpenXR,
# no OpenGL, so a test, a game, a batch job or another engine can use it.
# Each area of src/ lists its own sources with target_sources().
add_library(egoreach_core STATIC)
add_library(egoreach::core ALIAS egoreach_core)

target_include_directories(egoreach_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(egoreach_core
  PUBLIC glm::glm
  PRIVATE Eigen3::Eigen)
target_compile_definitions(egoreach_core PUBLIC GLM_ENABLE_EXPERIMENTAL)
set_target_properties(egoreach_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
egoreach_target_warnings(egoreach_core)

foreach(area skeleton motion body egocentric distortion ik filter pipeline retarget calibration
    task metrics simulation)
  add_subdirectory(src/${area})
endforeach()
