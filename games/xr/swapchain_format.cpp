#include "xr/swapchain_format.h"

#include <algorithm>
#include <array>

namespace egoreach::xr {
namespace {

// GL internal format values (glcorearb.h), spelled out so this stays free of GL headers.
constexpr std::array<ColourFormat, 4> kPreferred = {{
    {0x8C43, "GL_SRGB8_ALPHA8"},
    {0x881A, "GL_RGBA16F"},
    {0x8059, "GL_RGB10_A2"},
    {0x8058, "GL_RGBA8"},
}};

}  // namespace

std::optional<ColourFormat> choose_colour_format(std::span<const std::int64_t> listed) {
  for (const ColourFormat& f : kPreferred) {
    if (std::find(listed.begin(), listed.end(), f.gl_internal_format) != listed.end())
      return f;
  }
  return std::nullopt;
}

}  // namespace egoreach::xr
