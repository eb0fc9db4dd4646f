# egoreach::desktop: the desktop view (Qt Gui: a window with its own OpenGL context, drawn
# by egoreach::render): the game without a headset, driven by the mouse or a recorded motion
# (--desktop), and the therapist's spectator window of a headset session (--xr). The only
# games target that uses Qt.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)

add_library(egoreach_desktop STATIC
  body_ray.cpp
  desktop_answers.cpp
  desktop_clock.cpp
  desktop_presenter.cpp
  desktop_view.cpp
  desktop_window.cpp
  mouse_input.cpp
  observer_camera.cpp
  replay_input.cpp
  spectator_window.cpp
)
add_library(egoreach::desktop ALIAS egoreach_desktop)
target_link_libraries(egoreach_desktop PUBLIC egoreach::render egoreach::games Qt6::Gui)
egoreach_target_warnings(egoreach_desktop)
