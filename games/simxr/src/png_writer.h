#pragma once
// PNG encoding of an 8-bit RGBA image (zlib deflate, filter 0), for the eye images the runtime
// dumps. Pixels are rows top to bottom, 4 bytes a pixel.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "egoreach/core/result.h"

namespace egoreach::simxr {

// Precondition: rgba.size() == width * height * 4, width and height > 0.
std::vector<std::uint8_t> encode_png_rgba(std::span<const std::uint8_t> rgba, std::uint32_t width,
                                          std::uint32_t height);

// Writes the PNG to `path` through a temporary file renamed over it, so a reader never sees a
// half-written image. Errors name the path.
Status write_png_rgba(const std::string& path, std::span<const std::uint8_t> rgba,
                      std::uint32_t width, std::uint32_t height);

}  // namespace egoreach::simxr
