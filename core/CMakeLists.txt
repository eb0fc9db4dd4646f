# egoreach::core: the motion engine. Pure C++20 with GLM and Eigen: no Qt, no OpenXR,
# no OpenGL, so a test, a game, a batch job or another engine can use it.
# Each area of src/ lists its own sources with target_sources().
add_library(egoreach_core STATIC)
add_library(egoreach::core ALIAS egoreach_core)

target_include_directories(egoreach_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(egoreach_core
  PUBLIC glm::glm
  PRIVATE Eigen3::Eigen)
target_compile_definitions(egoreach_core PUBLIC GLM_ENABLE_EXPERIMENTAL)
set_target_properties(egoreach_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
egoreach_target_warnings(egoreach_core)
# Nothing reads errno after a math call: without it sqrt() is one instruction.
target_compile_options(egoreach_core PRIVATE -fno-math-errno)

# Files whose loops over the body's elements must vectorise (see src/simd/vector_clones.h):
# -O3, and FP operations that may run speculatively (each loop computes every candidate
# unconditionally and selects, so nothing traps unseen). No contraction into FMA, so that
# every CPU computes the same floats.
function(egoreach_vectorised_sources)
  set_source_files_properties(${ARGN} TARGET_DIRECTORY egoreach_core
    PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math;-ffp-contract=off")
endfunction()

foreach(area io skeleton motion body egocentric distortion ik filter pipeline retarget calibration
    task metrics simulation tracking instruments)
  add_subdirectory(src/${area})
endforeach()
