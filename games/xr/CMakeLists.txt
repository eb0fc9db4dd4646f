# egoreach::xr: the OpenXR client (OpenXR 1.0 through the system's loader, the Xlib / GLX
# binding of XR_KHR_opengl_enable or XR_MND_headless): the headset session and its frame
# loop, the patient's input from the tracked devices, the eyes' presentation. No Qt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENXR REQUIRED IMPORTED_TARGET openxr)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

add_library(egoreach_xr STATIC
  headset_calibration_phase.cpp
  headset_input.cpp
  headset_presenter.cpp
  headset_session.cpp
  session_lifecycle.cpp
  swapchain_format.cpp
  target_reached.cpp
  xr_result.cpp
)
add_library(egoreach::xr ALIAS egoreach_xr)
target_link_libraries(egoreach_xr
  PUBLIC egoreach::render egoreach::games PkgConfig::OPENXR
  PRIVATE PkgConfig::EPOXY)
# The simulated runtime's vendor extension (a C header of games/simxr), used when a runtime
# lists it.
target_include_directories(egoreach_xr PRIVATE ${PROJECT_SOURCE_DIR}/games/simxr/include)
egoreach_target_warnings(egoreach_xr)
# OpenXR structures are written as the specification's samples write them, `XrFoo foo{XR_TYPE_FOO};`:
# the type set, every other member zero-initialised.
target_compile_options(egoreach_xr PRIVATE -Wno-missing-field-initializers)
