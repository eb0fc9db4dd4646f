# Tests of the renderer (egoreach::render): what a frame draws, as data (label games), and
# the drawing itself in an OpenGL context under Xvfb (label xr).
foreach(unit bitmap_font camera panel questionnaire_panel avatar_geometry)
  egoreach_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES egoreach::render LABEL games)
endforeach()
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
egoreach_add_test(test_renderer SOURCES test_renderer.cpp
  LIBRARIES egoreach::render PkgConfig::EPOXY Qt6::Gui LABEL xr XVFB)
