#include "legacy_motion.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace egoreach::db::testing {

namespace {

template <typename T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

std::int16_t quantise(float q) {
  return static_cast<std::int16_t>(std::lround(std::clamp(q, -1.0f, 1.0f) * 32767.0f));
}

}  // namespace

std::string encode_legacy_motion(std::span<const MotionFrame> frames, std::uint16_t joints) {
  std::string out("EGMO");
  put<std::uint16_t>(out, 1);
  put<std::uint16_t>(out, joints);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(frames.size()));
  for (const MotionFrame& f : frames) {
    put<double>(out, f.time_s);
    for (const JointSample& j : f.joints) {
      put<float>(out, j.position_world_m.x);
      put<float>(out, j.position_world_m.y);
      put<float>(out, j.position_world_m.z);
      const glm::quat q = j.rotation_world.w < 0.0f ? -j.rotation_world : j.rotation_world;
      put<std::int16_t>(out, quantise(q.x));
      put<std::int16_t>(out, quantise(q.y));
      put<std::int16_t>(out, quantise(q.z));
      put<std::int16_t>(out, quantise(q.w));
    }
  }
  return out;
}

}  // namespace egoreach::db::testing
