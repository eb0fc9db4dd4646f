#include "motion_format_v1.h"

#include <string>

#include "byte_io.h"

namespace egoreach::db::detail {

Result<std::vector<MotionFrame>> decode_legacy_motion(std::string_view bytes) {
  ByteReader in(bytes);
  std::uint32_t magic = 0;
  std::uint16_t version = 0, joints = 0;
  std::uint32_t frames = 0;
  if (!in.get(magic) || !in.get(version) || !in.get(joints) || !in.get(frames)) {
    return make_error("motion recording: " + std::to_string(bytes.size()) +
                      " bytes, shorter than the 12-byte header of format 1");
  }
  if (magic != 0x4f4d4745)  // "EGMO", little-endian
    return make_error("motion recording: bad magic at byte 0 (expected EGMO)");
  if (version != kLegacyMotionFormatVersion)
    return make_error("motion recording: format version " + std::to_string(version) +
                      " at byte 4, expected 1");
  if (joints == 0)
    return make_error("motion recording: joint count 0 at byte 6");
  const std::size_t frame_bytes = sizeof(double) + joints * kLegacyMotionJointBytes;
  const std::size_t expected = kLegacyMotionHeaderBytes + frames * frame_bytes;
  if (bytes.size() != expected) {
    return make_error("motion recording: " + std::to_string(bytes.size()) + " bytes, expected " +
                      std::to_string(expected) + " for " + std::to_string(frames) + " frames of " +
                      std::to_string(joints) + " joints in format 1 (truncated or corrupt)");
  }
  std::vector<MotionFrame> out(frames);
  for (MotionFrame& f : out) {
    (void)in.get(f.time_s);
    f.joints.resize(joints);
    for (JointSample& j : f.joints) {
      float p[3];
      std::int16_t q[4];
      for (float& v : p)
        (void)in.get(v);
      for (std::int16_t& v : q)
        (void)in.get(v);
      j.position_world_m = {p[0], p[1], p[2]};
      // Renormalising removes most of the quantisation error's effect on the length.
      j.rotation_world = glm::normalize(
          glm::quat(q[3] / 32767.0f, q[0] / 32767.0f, q[1] / 32767.0f, q[2] / 32767.0f));
    }
  }
  return out;
}

}  // namespace egoreach::db::detail
