#pragma once
// The OpenGL 3.3 core renderer shared by the headset's eyes and the desktop window. It
// draws a DrawList (draw_list.h) into whatever framebuffer is bound: a swapchain image's,
// or a window's. Per frame: upload() the list once, then draw() it from each camera.
// Needs a current OpenGL context of version 3.3 or later; the GL functions come from
// libepoxy, so any context the caller made current (GLX, Qt's) works. Shaders are strings
// in renderer.cpp. Everything here runs on the context's thread.
// Units: metres; frame: world.

#include <cstdint>
#include <memory>
#include <vector>

#include "egoreach/core/result.h"
#include "render/camera.h"
#include "render/draw_list.h"

namespace egoreach::render {

// How the target stores colour: as sRGB bytes (a plain RGBA8 image, a window), or
// linearly (an sRGB image, which encodes on write, or a floating-point one).
enum class ColourEncoding { kSrgbBytes, kLinear };

class Renderer {
 public:
  // Errors: no current context, a version below 3.3, a shader that does not compile.
  static Result<std::unique_ptr<Renderer>> create();
  // Deletes its GL objects: the context it was created in must be current.
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Takes the list's triangles and glyphs to the GPU; `list` must stay unchanged until the
  // last draw() of this frame.
  void upload(const DrawList& list);
  // Binds `framebuffer` (0: the window's), clears its viewport and draws the uploaded list
  // from `camera`.
  void draw(unsigned framebuffer, const Camera& camera, const Viewport& viewport,
            ColourEncoding encoding);

  // The bound read framebuffer's pixels in `viewport`, RGBA, bottom row first (GL's
  // order), after finishing every command: for tests and grabbing a frame.
  static std::vector<std::uint8_t> read_pixels(const Viewport& viewport);

 private:
  Renderer() = default;
  Status build();

  const DrawList* list_ = nullptr;
  unsigned solid_program_ = 0, text_program_ = 0;
  unsigned shape_vao_ = 0, shape_vbo_ = 0;
  unsigned mesh_vao_ = 0, mesh_vbo_ = 0;
  unsigned glyph_vao_ = 0, glyph_vbo_ = 0;
  unsigned font_texture_ = 0;
  struct Range {
    int first = 0;
    int count = 0;
  };
  Range sphere_, cylinder_, box_;
  int mesh_vertices_ = 0, glyph_vertices_ = 0;
  std::size_t mesh_capacity_ = 0, glyph_capacity_ = 0;  // vertices the buffers hold
  std::vector<float> glyph_scratch_;
  // Uniform locations.
  int u_view_projection_ = -1, u_model_ = -1, u_normal_matrix_ = -1, u_colour_ = -1;
  int u_emission_ = -1, u_vertex_colour_ = -1, u_eye_ = -1, u_linear_ = -1;
  int u_text_view_projection_ = -1, u_text_linear_ = -1, u_atlas_ = -1;
};

}  // namespace egoreach::render
