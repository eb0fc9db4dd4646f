#pragma once
// The compact binary motion format of a trial (docs/database.md). Little-endian:
//   header  "EGMO" | u16 format version (1) | u16 joint count N | u32 frame count F
//   frame   f64 time (s, from the session's clock) then N x
//           { f32 x, y, z position (world frame, metres) | i16 x, y, z, w rotation }
// A rotation component q is stored as round(q * 32767): error <= 1/65534 per component,
// under 0.004 degrees. A frame is 8 + 20 N bytes (90 Hz, 20 joints: 36.7 kB/s).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/result.h"

namespace egoreach::db {

inline constexpr std::uint16_t kMotionFormatVersion = 1;
inline constexpr std::size_t kMotionHeaderBytes = 12;
inline constexpr std::size_t kMotionJointBytes = 20;

struct JointSample {
  glm::vec3 position_world_m{0.0f};
  glm::quat rotation_world{1.0f, 0.0f, 0.0f, 0.0f};  // unit quaternion
};

struct MotionFrame {
  double time_s = 0.0;
  std::vector<JointSample> joints;
};

std::size_t motion_frame_bytes(std::size_t joint_count);

// Appends frames to an encoding in progress (starts with a header when `out` is empty).
class MotionEncoder {
 public:
  explicit MotionEncoder(std::uint16_t joint_count);
  void add(double time_s, std::span<const JointSample> joints);  // joints.size() == count
  std::uint32_t frame_count() const { return frames_; }
  std::uint16_t joint_count() const { return joints_; }
  // The encoded bytes; the encoder is empty afterwards.
  std::string take();

 private:
  void write_header();
  std::uint16_t joints_;
  std::uint32_t frames_ = 0;
  std::string bytes_;
};

// Decodes a recording; the error says what is wrong at which byte offset.
Result<std::vector<MotionFrame>> decode_motion(const std::string& bytes);

}  // namespace egoreach::db
