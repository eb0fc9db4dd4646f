// clang-format off
#include <epoxy/gl.h>  // before any other GL header (Qt's)
// clang-format on

#include "glx_binding_of_window.h"

#include <QtGui/qguiapplication_platform.h>
#include <QtGui/qopenglcontext_platform.h>
#include <QGuiApplication>
#include <QOpenGLContext>

// Xlib's macros (Status, Bool, None) would break the headers above, so GLX comes last.
// clang-format off
#include <epoxy/glx.h>
// clang-format on

namespace egoreach::play {

Result<xr::GlxBinding> glx_binding_of(desktop::DesktopWindow& window) {
  auto* x11 = qGuiApp->nativeInterface<QNativeInterface::QX11Application>();
  auto* glx = window.context().nativeInterface<QNativeInterface::QGLXContext>();
  if (x11 == nullptr || glx == nullptr) {
    return make_error(
        "--xr: the window's OpenGL context is not an X11 GLX context, which OpenXR's OpenGL "
        "binding needs (run on X11, or set QT_QPA_PLATFORM=xcb)");
  }
  Display* display = x11->display();
  const GLXContext context = glx->nativeContext();
  int config_id = 0;
  if (glXQueryContext(display, context, GLX_FBCONFIG_ID, &config_id) != 0)
    return make_error("--xr: GLX does not say which configuration the window's context has");
  const int wanted[] = {GLX_FBCONFIG_ID, config_id, 0};
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(display, DefaultScreen(display), wanted, &count);
  if (configs == nullptr || count < 1)
    return make_error("--xr: GLX does not find the window context's configuration");
  xr::GlxBinding binding;
  binding.display = display;
  binding.fb_config = configs[0];
  XFree(configs);
  int visual = 0;
  glXGetFBConfigAttrib(display, static_cast<GLXFBConfig>(binding.fb_config), GLX_VISUAL_ID,
                       &visual);
  binding.visual_id = static_cast<std::uint32_t>(visual);
  binding.drawable = static_cast<unsigned long>(window.winId());
  binding.context = context;
  return binding;
}

}  // namespace egoreach::play
