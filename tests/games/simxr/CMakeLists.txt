# Tests of the simulated OpenXR runtime (label xr, under xvfb-run): Debian's hello_xr on it,
# a client of its own through the standard loader (in order and in misuse), and its parts.
find_package(OpenXR REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
find_package(Qt6 REQUIRED COMPONENTS Gui)
find_package(X11 REQUIRED)

# hello_xr's window code reads the X server's video modes, which Xvfb lacks (vidmode_shim.cpp).
add_library(egoreach_test_vidmode_shim MODULE vidmode_shim.cpp)
target_link_libraries(egoreach_test_vidmode_shim PRIVATE X11::X11 X11::Xxf86vm ${CMAKE_DL_LIBS})
set_target_properties(egoreach_test_vidmode_shim PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/lib)

set(simxr_test_definitions
  EGOREACH_SIMXR_MANIFEST="${PROJECT_BINARY_DIR}/bin/egoreach-simxr.json"
  EGOREACH_SIMXR_LIBRARY="$<TARGET_FILE:egoreach_simxr>"
  EGOREACH_VIDMODE_SHIM="$<TARGET_FILE:egoreach_test_vidmode_shim>")

egoreach_add_test(test_simxr_hello_xr SOURCES test_simxr_hello_xr.cpp LIBRARIES Qt6::Gui LABEL xr XVFB)
target_compile_definitions(test_simxr_hello_xr PRIVATE ${simxr_test_definitions})
add_dependencies(test_simxr_hello_xr egoreach_simxr egoreach_test_vidmode_shim)

# The tests' OpenXR client through the standard loader (also the runtime's benchmark's).
add_library(egoreach_simxr_test_client STATIC xr_test_client.cpp)
target_include_directories(egoreach_simxr_test_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(egoreach_simxr_test_client PUBLIC OpenXR::openxr_loader OpenXR::headers)
egoreach_target_warnings(egoreach_simxr_test_client)
target_compile_options(egoreach_simxr_test_client PRIVATE -Wno-missing-field-initializers)

egoreach_add_test(test_simxr_client
  SOURCES test_simxr_client.cpp gl_test_context.cpp
  LIBRARIES egoreach::core egoreach_simxr_test_client OpenGL::OpenGL OpenGL::GLX X11::X11 Qt6::Gui
  LABEL xr XVFB)
target_compile_definitions(test_simxr_client PRIVATE ${simxr_test_definitions}
  XR_USE_PLATFORM_XLIB XR_USE_GRAPHICS_API_OPENGL)
target_include_directories(test_simxr_client PRIVATE ${PROJECT_SOURCE_DIR}/games/simxr/include)
add_dependencies(test_simxr_client egoreach_simxr)

egoreach_add_test(test_simxr_parts SOURCES test_simxr_parts.cpp
  LIBRARIES egoreach_simxr_runtime Qt6::Gui LABEL xr)

# OpenXR's idiom initialises a structure with its type alone ({XR_TYPE_...}), the rest zero.
foreach(test test_simxr_client test_simxr_hello_xr)
  target_compile_options(${test} PRIVATE -Wno-missing-field-initializers)
endforeach()
