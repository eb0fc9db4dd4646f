// Before any GL header (gl_test_context.h includes glx.h): the GL 3 prototypes.
#define GL_GLEXT_PROTOTYPES 1
#include "gl_test_context.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <GL/glxext.h>

namespace egoreach::test {

std::unique_ptr<GlTestContext> GlTestContext::create(std::string& why) {
  std::unique_ptr<GlTestContext> c(new GlTestContext());
  c->display_ = XOpenDisplay(nullptr);
  if (c->display_ == nullptr) {
    why = "no X display (run under xvfb-run)";
    return nullptr;
  }
  const int attributes[] = {GLX_DRAWABLE_TYPE,
                            GLX_PBUFFER_BIT,
                            GLX_RENDER_TYPE,
                            GLX_RGBA_BIT,
                            GLX_RED_SIZE,
                            8,
                            GLX_GREEN_SIZE,
                            8,
                            GLX_BLUE_SIZE,
                            8,
                            None};
  int count = 0;
  GLXFBConfig* configs =
      glXChooseFBConfig(c->display_, DefaultScreen(c->display_), attributes, &count);
  if (configs == nullptr || count == 0) {
    why = "no GLX framebuffer configuration";
    return nullptr;
  }
  c->config_ = configs[0];
  XFree(configs);
  int visual = 0;
  glXGetFBConfigAttrib(c->display_, c->config_, GLX_VISUAL_ID, &visual);
  c->visual_id_ = static_cast<unsigned>(visual);
  const auto create_context = reinterpret_cast<PFNGLXCREATECONTEXTATTRIBSARBPROC>(
      glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glXCreateContextAttribsARB")));
  const int context_attributes[] = {GLX_CONTEXT_MAJOR_VERSION_ARB,
                                    3,
                                    GLX_CONTEXT_MINOR_VERSION_ARB,
                                    3,
                                    GLX_CONTEXT_PROFILE_MASK_ARB,
                                    GLX_CONTEXT_CORE_PROFILE_BIT_ARB,
                                    None};
  c->context_ = create_context != nullptr
                    ? create_context(c->display_, c->config_, nullptr, True, context_attributes)
                    : nullptr;
  const int pbuffer_attributes[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 16, None};
  c->pbuffer_ = glXCreatePbuffer(c->display_, c->config_, pbuffer_attributes);
  if (c->context_ == nullptr ||
      !glXMakeContextCurrent(c->display_, c->pbuffer_, c->pbuffer_, c->context_)) {
    why = "no OpenGL 3.3 core context";
    return nullptr;
  }
  glGenFramebuffers(1, &c->framebuffer_);
  return c;
}

GlTestContext::~GlTestContext() {
  if (display_ == nullptr)
    return;
  if (context_ != nullptr) {
    glDeleteFramebuffers(1, &framebuffer_);
    glXMakeContextCurrent(display_, None, None, nullptr);
    glXDestroyContext(display_, context_);
  }
  if (pbuffer_ != 0)
    glXDestroyPbuffer(display_, pbuffer_);
  XCloseDisplay(display_);
}

XrGraphicsBindingOpenGLXlibKHR GlTestContext::binding() const {
  XrGraphicsBindingOpenGLXlibKHR b{XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR};
  b.xDisplay = display_;
  b.visualid = visual_id_;
  b.glxFBConfig = config_;
  b.glxDrawable = pbuffer_;
  b.glxContext = context_;
  return b;
}

bool GlTestContext::paint(unsigned texture, const float rgba[4], int x, int y, int w, int h,
                          const float inner[4]) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return false;
  glDisable(GL_SCISSOR_TEST);
  glClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, w, h);
  glClearColor(inner[0], inner[1], inner[2], inner[3]);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glFinish();
  return glGetError() == GL_NO_ERROR;
}

bool GlTestContext::texture_size(unsigned texture, int& width, int& height) {
  if (glIsTexture(texture) != GL_TRUE)
    return false;
  glBindTexture(GL_TEXTURE_2D, texture);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &height);
  glBindTexture(GL_TEXTURE_2D, 0);
  return glGetError() == GL_NO_ERROR;
}

}  // namespace egoreach::test
