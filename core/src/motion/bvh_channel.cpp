#include "egoreach/core/motion/bvh_channel.h"

#include <array>

namespace egoreach {
namespace {
constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};
}  // namespace

std::string_view bvh_channel_name(BvhChannel channel) {
  return kChannelNames[static_cast<std::size_t>(channel)];
}

std::optional<BvhChannel> bvh_channel_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    if (kChannelNames[i] == name)
      return static_cast<BvhChannel>(i);
  }
  return std::nullopt;
}

}  // namespace egoreach
