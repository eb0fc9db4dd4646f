#pragma once
// An OpenGL 3.3 core context on the X display (Xvfb in the tests), current on the calling
// thread, with the XR_KHR_opengl_enable Xlib binding that names it.

#include <memory>
#include <string>

#include <openxr/openxr.h>
// clang-format off
#include <GL/glx.h>
#include <openxr/openxr_platform.h>
// clang-format on
#undef Status

namespace egoreach::test {

class GlTestContext {
 public:
  // Null with `why` set when there is no display or no such context.
  static std::unique_ptr<GlTestContext> create(std::string& why);
  ~GlTestContext();
  GlTestContext(const GlTestContext&) = delete;
  GlTestContext& operator=(const GlTestContext&) = delete;

  XrGraphicsBindingOpenGLXlibKHR binding() const;
  // Clears the whole of `texture` (2D, RGBA8) to `rgba`, then the rectangle x, y, w, h (GL
  // coordinates: from the bottom left) to `inner`. Returns false on a GL error.
  bool paint(unsigned texture, const float rgba[4], int x, int y, int w, int h,
             const float inner[4]);
  // The texture's level-0 size, and whether the name is a texture.
  bool texture_size(unsigned texture, int& width, int& height);

 private:
  GlTestContext() = default;
  Display* display_ = nullptr;
  GLXFBConfig config_ = nullptr;
  GLXPbuffer pbuffer_ = 0;
  GLXContext context_ = nullptr;
  unsigned visual_id_ = 0;
  unsigned framebuffer_ = 0;
};

}  // namespace egoreach::test
