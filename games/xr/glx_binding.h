#pragma once
// The OpenGL context the headset's images are rendered in, as XR_KHR_opengl_enable's Xlib
// binding (XrGraphicsBindingOpenGLXlibKHR) needs it, without the X11 headers: whoever made
// the context (the desktop window, games/desktop) fills it in. The context must be current
// on the thread that runs the headset session, for the whole session.

#include <cstdint>

namespace egoreach::xr {

struct GlxBinding {
  void* display = nullptr;      // Display*
  std::uint32_t visual_id = 0;  // VisualID of the context's visual
  void* fb_config = nullptr;    // GLXFBConfig
  unsigned long drawable = 0;   // GLXDrawable (a window)
  void* context = nullptr;      // GLXContext
};

}  // namespace egoreach::xr
