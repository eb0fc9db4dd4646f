# egoreach::render: the OpenGL 3.3 core renderer shared by the headset's eyes and the
# desktop window (the avatar, the targets, the room and chair, the question panel). No Qt,
# no OpenXR: the GL functions come from libepoxy, in whatever context the caller made
# current. What a frame shows is built as plain data first (draw_list.h), so it is tested
# without a GPU.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

add_library(egoreach_render STATIC
  avatar_geometry.cpp
  bitmap_font.cpp
  camera.cpp
  draw_list.cpp
  frame_content.cpp
  panel.cpp
  question_panel.cpp
  renderer.cpp
  room.cpp
  scene_geometry.cpp
)
add_library(egoreach::render ALIAS egoreach_render)
target_link_libraries(egoreach_render PUBLIC egoreach::games PRIVATE PkgConfig::EPOXY)
set_target_properties(egoreach_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
egoreach_target_warnings(egoreach_render)
