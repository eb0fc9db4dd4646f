#pragma once
// The spectator window's OpenGL context as XR_KHR_opengl_enable's Xlib binding needs it:
// Qt's GLX context, the X display, the context's frame-buffer configuration and visual, and
// the window as the drawable. Errors: Qt does not run on X11 with GLX (Wayland, EGL).

#include "desktop/desktop_window.h"
#include "egoreach/core/result.h"
#include "xr/glx_binding.h"

namespace egoreach::play {

Result<xr::GlxBinding> glx_binding_of(desktop::DesktopWindow& window);

}  // namespace egoreach::play
