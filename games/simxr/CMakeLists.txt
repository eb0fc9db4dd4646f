# egoreach_simxr: a simulated OpenXR 1.0 runtime, loaded by the standard loader through
# XR_RUNTIME_JSON=<build>/bin/egoreach-simxr.json. A MODULE that exports only
# xrNegotiateLoaderRuntimeInterface; everything else is reached through its
# xrGetInstanceProcAddr. Poses come from a BVH replay or a scripted seated patient (core's
# simulated patient, driven through the XR_EGOREACH_simulated_patient extension).
find_package(OpenXR REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

# The runtime's code, a static library so that tests can reach its parts; the module adds
# the negotiation function.
add_library(egoreach_simxr_runtime STATIC
  src/actions.cpp
  src/device_paths.cpp
  src/dispatch.cpp
  src/frame.cpp
  src/frame_timing.cpp
  src/gl_context.cpp
  src/hand_tracking.cpp
  src/haptics_log.cpp
  src/image_dump.cpp
  src/instance.cpp
  src/interaction_profiles.cpp
  src/patient_extension.cpp
  src/paths.cpp
  src/png_writer.cpp
  src/pose_source.cpp
  src/runtime.cpp
  src/session.cpp
  src/settings.cpp
  src/spaces.cpp
  src/swapchain.cpp
  src/system.cpp
  src/vive_trackers.cpp
)
target_include_directories(egoreach_simxr_runtime
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(egoreach_simxr_runtime PUBLIC
  egoreach::games OpenXR::headers OpenGL::OpenGL OpenGL::GLX ZLIB::ZLIB Threads::Threads)
# XR_NO_PROTOTYPES: the runtime never calls the loader's functions by mistake.
target_compile_definitions(egoreach_simxr_runtime PUBLIC
  XR_NO_PROTOTYPES XR_USE_PLATFORM_XLIB XR_USE_GRAPHICS_API_OPENGL)
set_target_properties(egoreach_simxr_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
egoreach_target_warnings(egoreach_simxr_runtime)

add_library(egoreach_simxr MODULE src/loader_negotiation.cpp)
target_link_libraries(egoreach_simxr PRIVATE egoreach_simxr_runtime)
# Only the negotiation function leaves the library (loader specification, "Runtime Exporting
# of Commands"); the statically linked core and games stay inside too.
set_target_properties(egoreach_simxr PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
target_link_options(egoreach_simxr PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/exports.map -Wl,--exclude-libs,ALL
  -Wl,-Bsymbolic -Wl,--no-undefined)
set_property(TARGET egoreach_simxr APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/exports.map)
egoreach_target_warnings(egoreach_simxr)

# The manifest, beside the executables; the library path is relative to it so that the build
# folder can move.
file(RELATIVE_PATH simxr_library_path ${PROJECT_BINARY_DIR}/bin
  ${PROJECT_BINARY_DIR}/lib/${CMAKE_SHARED_MODULE_PREFIX}egoreach_simxr${CMAKE_SHARED_MODULE_SUFFIX})
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/bin/egoreach-simxr.json CONTENT
"{
    \"file_format_version\": \"1.0.0\",
    \"runtime\": {
        \"name\": \"EgoReach simulated runtime\",
        \"library_path\": \"${simxr_library_path}\"
    }
}
")
