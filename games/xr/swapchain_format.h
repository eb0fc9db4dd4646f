#pragma once
// Which colour format the eyes' swapchains use, among those the runtime lists
// (xrEnumerateSwapchainFormats, GL internal formats), in our order of preference:
// GL_SRGB8_ALPHA8 (8 bits without banding), GL_RGBA16F, GL_RGB10_A2, GL_RGBA8. OpenXR
// treats every format but the sRGB ones as linear values, so the renderer always writes
// linear colour (an sRGB image encodes it on write).

#include <cstdint>
#include <optional>
#include <span>

namespace egoreach::xr {

struct ColourFormat {
  std::int64_t gl_internal_format = 0;
  const char* name = "";
};

// Empty when the runtime lists none of them.
std::optional<ColourFormat> choose_colour_format(std::span<const std::int64_t> listed);

}  // namespace egoreach::xr
