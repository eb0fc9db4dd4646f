#include "gl_context.h"

#include "runtime.h"
// After runtime.h: Xlib's macros (Status) would hide the project's names.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>

namespace egoreach::simxr {
namespace {

// Every GL function through glXGetProcAddressARB, into the runtime's own pointers: an
// application may define global symbols of the same names (hello_xr's loader does, as
// function pointer variables), which a direct call from the runtime would jump into.
struct Gl {
  decltype(&::glGetIntegerv) GetIntegerv;
  decltype(&::glGetError) GetError;
  decltype(&::glGenTextures) GenTextures;
  decltype(&::glDeleteTextures) DeleteTextures;
  decltype(&::glBindTexture) BindTexture;
  decltype(&::glTexImage2D) TexImage2D;
  PFNGLTEXIMAGE3DPROC TexImage3D;
  decltype(&::glTexParameteri) TexParameteri;
  decltype(&::glGetTexImage) GetTexImage;
  decltype(&::glPixelStorei) PixelStorei;
  PFNGLBINDBUFFERPROC BindBuffer;
};

template <typename Function>
void load(Function& function, const char* name) {
  function =
      reinterpret_cast<Function>(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name)));
}

const Gl& gl() {
  static const Gl functions = [] {
    Gl f{};
    load(f.GetIntegerv, "glGetIntegerv");
    load(f.GetError, "glGetError");
    load(f.GenTextures, "glGenTextures");
    load(f.DeleteTextures, "glDeleteTextures");
    load(f.BindTexture, "glBindTexture");
    load(f.TexImage2D, "glTexImage2D");
    load(f.TexImage3D, "glTexImage3D");
    load(f.TexParameteri, "glTexParameteri");
    load(f.GetTexImage, "glGetTexImage");
    load(f.PixelStorei, "glPixelStorei");
    load(f.BindBuffer, "glBindBuffer");
    return f;
  }();
  return functions;
}

struct FormatInfo {
  GLenum internal, format, type;
};

FormatInfo format_info(std::int64_t internal) {
  switch (internal) {
    case GL_DEPTH_COMPONENT32F:
      return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT};
    case GL_DEPTH_COMPONENT24:
      return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT};
    case GL_DEPTH_COMPONENT16:
      return {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT};
    case GL_RGBA16F:
      return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
    default:
      return {static_cast<GLenum>(internal), GL_RGBA, GL_UNSIGNED_BYTE};
  }
}

// Saves and restores the state the runtime's own GL calls change.
class SavedState {
 public:
  SavedState() {
    gl().GetIntegerv(GL_TEXTURE_BINDING_2D, &texture_2d_);
    gl().GetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &texture_array_);
    gl().GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pack_buffer_);
    gl().GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpack_buffer_);
    gl().GetIntegerv(GL_PACK_ALIGNMENT, &pack_alignment_);
    gl().GetIntegerv(GL_PACK_ROW_LENGTH, &pack_row_length_);
    gl().GetIntegerv(GL_PACK_SKIP_ROWS, &pack_skip_rows_);
    gl().GetIntegerv(GL_PACK_SKIP_PIXELS, &pack_skip_pixels_);
    gl().BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl().BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    gl().PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl().PixelStorei(GL_PACK_ROW_LENGTH, 0);
    gl().PixelStorei(GL_PACK_SKIP_ROWS, 0);
    gl().PixelStorei(GL_PACK_SKIP_PIXELS, 0);
  }
  ~SavedState() {
    gl().BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture_2d_));
    gl().BindTexture(GL_TEXTURE_2D_ARRAY, static_cast<GLuint>(texture_array_));
    gl().BindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(pack_buffer_));
    gl().BindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(unpack_buffer_));
    gl().PixelStorei(GL_PACK_ALIGNMENT, pack_alignment_);
    gl().PixelStorei(GL_PACK_ROW_LENGTH, pack_row_length_);
    gl().PixelStorei(GL_PACK_SKIP_ROWS, pack_skip_rows_);
    gl().PixelStorei(GL_PACK_SKIP_PIXELS, pack_skip_pixels_);
  }
  SavedState(const SavedState&) = delete;
  SavedState& operator=(const SavedState&) = delete;

 private:
  GLint texture_2d_ = 0, texture_array_ = 0, pack_buffer_ = 0, unpack_buffer_ = 0;
  GLint pack_alignment_ = 4, pack_row_length_ = 0, pack_skip_rows_ = 0, pack_skip_pixels_ = 0;
};

}  // namespace

bool session_context_current(const Session& session) {
  return session.glx_context != nullptr &&
         glXGetCurrentContext() == static_cast<GLXContext>(session.glx_context);
}

namespace {

struct NamedFormat {
  std::string_view name;
  std::int64_t format;
  bool listed_by_default;
};
#define SIMXR_FORMAT(name, by_default) \
  NamedFormat {                        \
#name, name, by_default            \
  }
constexpr NamedFormat kFormats[] = {
    SIMXR_FORMAT(GL_RGBA8, true),
    SIMXR_FORMAT(GL_RGB10_A2, true),
    SIMXR_FORMAT(GL_RGBA16F, true),
    SIMXR_FORMAT(GL_RGBA8_SNORM, true),
    SIMXR_FORMAT(GL_DEPTH_COMPONENT32F, true),
    SIMXR_FORMAT(GL_DEPTH_COMPONENT24, true),
    SIMXR_FORMAT(GL_DEPTH_COMPONENT16, true),
    SIMXR_FORMAT(GL_SRGB8_ALPHA8, false),
    SIMXR_FORMAT(GL_SRGB8, false),
};
#undef SIMXR_FORMAT

}  // namespace

std::vector<std::int64_t> default_swapchain_formats() {
  std::vector<std::int64_t> list;
  for (const NamedFormat& f : kFormats)
    if (f.listed_by_default)
      list.push_back(f.format);
  return list;
}

std::optional<std::int64_t> swapchain_format_named(std::string_view name) {
  for (const NamedFormat& f : kFormats)
    if (f.name == name)
      return f.format;
  return std::nullopt;
}

std::string swapchain_format_names() {
  std::string names;
  for (const NamedFormat& f : kFormats)
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

bool is_depth_format(std::int64_t format) {
  return format == GL_DEPTH_COMPONENT32F || format == GL_DEPTH_COMPONENT24 ||
         format == GL_DEPTH_COMPONENT16;
}

bool create_textures(Swapchain& swapchain, std::uint32_t image_count, std::string& why) {
  const XrSwapchainCreateInfo& info = swapchain.info;
  const FormatInfo f = format_info(info.format);
  const GLenum target = info.arraySize > 1 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
  SavedState saved;
  while (gl().GetError() != GL_NO_ERROR) {
  }
  swapchain.textures.resize(image_count);
  gl().GenTextures(static_cast<GLsizei>(image_count), swapchain.textures.data());
  for (const GLuint texture : swapchain.textures) {
    gl().BindTexture(target, texture);
    for (std::uint32_t level = 0; level < info.mipCount; ++level) {
      const auto w = static_cast<GLsizei>(std::max(1u, info.width >> level));
      const auto h = static_cast<GLsizei>(std::max(1u, info.height >> level));
      if (target == GL_TEXTURE_2D)
        gl().TexImage2D(target, static_cast<GLint>(level), static_cast<GLint>(f.internal), w, h, 0,
                        f.format, f.type, nullptr);
      else
        gl().TexImage3D(target, static_cast<GLint>(level), static_cast<GLint>(f.internal), w, h,
                        static_cast<GLsizei>(info.arraySize), 0, f.format, f.type, nullptr);
    }
    gl().TexParameteri(target, GL_TEXTURE_BASE_LEVEL, 0);
    gl().TexParameteri(target, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(info.mipCount - 1));
    gl().TexParameteri(target, GL_TEXTURE_MIN_FILTER,
                       info.mipCount > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    gl().TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  }
  if (const GLenum error = gl().GetError(); error != GL_NO_ERROR) {
    gl().DeleteTextures(static_cast<GLsizei>(image_count), swapchain.textures.data());
    swapchain.textures.clear();
    why = "OpenGL error " + std::to_string(error) + " creating the textures";
    return false;
  }
  return true;
}

void delete_textures(const Session& session, Swapchain& swapchain) {
  if (!swapchain.textures.empty() && session_context_current(session))
    gl().DeleteTextures(static_cast<GLsizei>(swapchain.textures.size()), swapchain.textures.data());
  swapchain.textures.clear();
}

std::vector<std::uint8_t> read_image_rgba8(const Swapchain& swapchain, std::uint32_t image,
                                           std::uint32_t layer, const XrRect2Di& rect) {
  const XrSwapchainCreateInfo& info = swapchain.info;
  const bool array = info.arraySize > 1;
  const std::size_t layer_bytes = std::size_t{info.width} * info.height * 4;
  std::vector<std::uint8_t> all(layer_bytes * (array ? info.arraySize : 1));
  {
    SavedState saved;
    const GLenum target = array ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
    gl().BindTexture(target, swapchain.textures[image]);
    gl().GetTexImage(target, 0, GL_RGBA, GL_UNSIGNED_BYTE, all.data());
  }
  const auto w = static_cast<std::size_t>(rect.extent.width);
  const auto h = static_cast<std::size_t>(rect.extent.height);
  std::vector<std::uint8_t> out(w * h * 4);
  const std::uint8_t* base = all.data() + (array ? layer_bytes * layer : 0);
  for (std::size_t y = 0; y < h; ++y) {
    // Row y from the top of the rectangle is GL row offset.y + h - 1 - y from the bottom.
    const std::size_t gl_row = static_cast<std::size_t>(rect.offset.y) + h - 1 - y;
    const std::uint8_t* from =
        base + (gl_row * info.width + static_cast<std::size_t>(rect.offset.x)) * 4;
    std::copy(from, from + w * 4, out.begin() + static_cast<std::ptrdiff_t>(y * w * 4));
  }
  return out;
}

}  // namespace egoreach::simxr
