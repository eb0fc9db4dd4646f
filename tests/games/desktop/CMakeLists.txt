# Tests of the desktop view (egoreach::desktop) in a real window under Xvfb (label xr).
egoreach_add_test(test_desktop_view SOURCES test_desktop_view.cpp
  LIBRARIES egoreach::desktop LABEL xr XVFB)
