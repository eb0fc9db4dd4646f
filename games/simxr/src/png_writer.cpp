#include "png_writer.h"

#include <cassert>

#include <zlib.h>

#include "egoreach/core/io/atomic_file.h"

namespace egoreach::simxr {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<std::uint8_t>(value >> shift));
}

void put_chunk(std::vector<std::uint8_t>& out, const char type[4],
               std::span<const std::uint8_t> data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(data.size() + 4));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::vector<std::uint8_t> encode_png_rgba(std::span<const std::uint8_t> rgba, std::uint32_t width,
                                          std::uint32_t height) {
  assert(width > 0 && height > 0);
  assert(rgba.size() == std::size_t{width} * height * 4);
  const std::size_t row = std::size_t{width} * 4;
  std::vector<std::uint8_t> raw;
  raw.reserve((row + 1) * height);
  for (std::uint32_t y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    const auto begin = rgba.begin() + static_cast<std::ptrdiff_t>(y * row);
    raw.insert(raw.end(), begin, begin + static_cast<std::ptrdiff_t>(row));
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> packed(packed_size);
  // Level 1: the dump runs beside a 90 Hz frame loop; size matters less than time.
  const int status =
      compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 1);
  assert(status == Z_OK);
  (void)status;
  packed.resize(packed_size);

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  put_u32(header, width);
  put_u32(header, height);
  header.insert(header.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, filter 0, no interlace
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", packed);
  put_chunk(png, "IEND", {});
  return png;
}

Status write_png_rgba(const std::string& path, std::span<const std::uint8_t> rgba,
                      std::uint32_t width, std::uint32_t height) {
  const std::vector<std::uint8_t> png = encode_png_rgba(rgba, width, height);
  // The eye images show the patient's avatar: patient data, like every other output.
  return replace_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace egoreach::simxr
