#pragma once
// Little-endian binary encoding for the stored formats: fixed-size values and zigzag
// LEB128 varints appended to a byte string, and a reader that checks every read against
// the end of its input (a damaged length can never make it read past the buffer).

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

namespace egoreach::db::detail {

static_assert(std::endian::native == std::endian::little,
              "the stored formats are little-endian; add byte swapping for this platform");

template <typename T>
void put(std::string& out, T value) {
  static_assert(std::is_trivially_copyable_v<T>);
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

// Zigzag keeps small negative numbers small: 0, -1, 1, -2 ... -> 0, 1, 2, 3 ...
inline std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
inline std::int64_t unzigzag(std::uint64_t u) {
  return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1);
}

inline void put_varint(std::string& out, std::int64_t value) {
  std::uint64_t u = zigzag(value);
  while (u >= 0x80) {
    out.push_back(static_cast<char>((u & 0x7f) | 0x80));
    u >>= 7;
  }
  out.push_back(static_cast<char>(u));
}

// Bytes put_varint writes for `value`.
inline int varint_size(std::int64_t value) {
  const std::uint64_t u = zigzag(value);
  return u == 0 ? 1 : static_cast<int>((std::bit_width(u) + 6) / 7);
}

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

  std::size_t offset() const { return at_; }
  std::size_t remaining() const { return bytes_.size() - at_; }

  template <typename T>
  bool get(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (remaining() < sizeof(T))
      return false;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool get_bytes(std::size_t n, std::string_view& out) {
    if (remaining() < n)
      return false;
    out = bytes_.substr(at_, n);
    at_ += n;
    return true;
  }
  // False at the end of the input, and for encodings longer than a 64-bit value needs
  // or not in the shortest form (which put_varint never writes).
  bool get_varint(std::int64_t& value) {
    std::uint64_t u = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (at_ == bytes_.size())
        return false;
      const auto byte = static_cast<std::uint8_t>(bytes_[at_++]);
      if (shift == 63 && byte > 1)
        return false;
      u |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
      if ((byte & 0x80) == 0) {
        if (byte == 0 && shift > 0)
          return false;
        value = unzigzag(u);
        return true;
      }
    }
    return false;
  }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace egoreach::db::detail
