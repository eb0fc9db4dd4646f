cmake_minimum_required(VERSION 3.25)

project(EgoReach
  VERSION 0.1.0
  DESCRIPTION "Egocentric movement amplification for upper-limb stroke rehabilitation in VR"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # The motion pipeline has a per-frame budget: an unoptimised default build would mislead.
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(EgoReachWarnings)
include(EgoReachHardening)

option(EGOREACH_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
option(EGOREACH_BUILD_TESTS "Build the tests and benchmarks" ON)

find_package(glm REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test Sql)

add_subdirectory(core)
add_subdirectory(instruments)
add_subdirectory(db)
add_subdirectory(games)
add_subdirectory(therapist-ui)
add_subdirectory(app)
add_subdirectory(installer)

if(EGOREACH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
