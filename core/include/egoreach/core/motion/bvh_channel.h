#pragma once
// The six channels a BVH joint can animate, and their spelling in the file.
// Position channels are in the file's length unit, rotation channels in degrees.

#include <optional>
#include <string_view>

namespace egoreach {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

inline constexpr bool is_rotation_channel(BvhChannel channel) {
  return channel >= BvhChannel::kXrotation;
}

// 0, 1 or 2 for the X, Y or Z axis the channel moves along or turns about.
inline constexpr int channel_axis(BvhChannel channel) {
  return static_cast<int>(channel) % 3;
}

// "Xposition", ..., "Zrotation".
std::string_view bvh_channel_name(BvhChannel channel);
// Exact (case-sensitive, as every exporter writes them) inverse of bvh_channel_name.
std::optional<BvhChannel> bvh_channel_from_name(std::string_view name);

}  // namespace egoreach
