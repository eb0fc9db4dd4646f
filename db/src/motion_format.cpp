#include "egoreach/db/motion_format.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>

namespace egoreach::db {

namespace {

static_assert(std::endian::native == std::endian::little,
              "the motion format is little-endian; add byte swapping for this platform");

template <typename T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

template <typename T>
T get(const std::string& in, std::size_t offset) {
  T value;
  std::memcpy(&value, in.data() + offset, sizeof(T));
  return value;
}

std::int16_t quantise(float q) {
  const float clamped = std::clamp(q, -1.0f, 1.0f);
  return static_cast<std::int16_t>(std::lround(clamped * 32767.0f));
}

}  // namespace

std::size_t motion_frame_bytes(std::size_t joint_count) {
  return sizeof(double) + joint_count * kMotionJointBytes;
}

MotionEncoder::MotionEncoder(std::uint16_t joint_count) : joints_(joint_count) {
  assert(joint_count > 0);
  write_header();
}

void MotionEncoder::write_header() {
  bytes_.clear();
  bytes_.append("EGMO", 4);
  put<std::uint16_t>(bytes_, kMotionFormatVersion);
  put<std::uint16_t>(bytes_, joints_);
  put<std::uint32_t>(bytes_, 0);  // frame count, patched by take()
}

void MotionEncoder::add(double time_s, std::span<const JointSample> joints) {
  assert(joints.size() == joints_);
  put<double>(bytes_, time_s);
  for (const JointSample& j : joints) {
    put<float>(bytes_, j.position_world_m.x);
    put<float>(bytes_, j.position_world_m.y);
    put<float>(bytes_, j.position_world_m.z);
    // A quaternion and its negation are the same rotation: store w >= 0 so the sign bit
    // carries no information worth keeping.
    const glm::quat q = j.rotation_world.w < 0.0f ? -j.rotation_world : j.rotation_world;
    put<std::int16_t>(bytes_, quantise(q.x));
    put<std::int16_t>(bytes_, quantise(q.y));
    put<std::int16_t>(bytes_, quantise(q.z));
    put<std::int16_t>(bytes_, quantise(q.w));
  }
  ++frames_;
}

std::string MotionEncoder::take() {
  std::memcpy(bytes_.data() + 8, &frames_, sizeof(frames_));
  std::string out = std::move(bytes_);
  frames_ = 0;
  write_header();
  return out;
}

Result<std::vector<MotionFrame>> decode_motion(const std::string& bytes) {
  if (bytes.size() < kMotionHeaderBytes) {
    return make_error("motion recording: " + std::to_string(bytes.size()) +
                      " bytes, shorter than the 12-byte header");
  }
  if (bytes.compare(0, 4, "EGMO") != 0) {
    return make_error("motion recording: bad magic at byte 0 (expected EGMO)");
  }
  const auto version = get<std::uint16_t>(bytes, 4);
  if (version != kMotionFormatVersion) {
    return make_error("motion recording: format version " + std::to_string(version) +
                      " at byte 4 is not supported (expected " +
                      std::to_string(kMotionFormatVersion) + ")");
  }
  const auto joints = get<std::uint16_t>(bytes, 6);
  const auto frames = get<std::uint32_t>(bytes, 8);
  if (joints == 0)
    return make_error("motion recording: joint count 0 at byte 6");
  const std::size_t expected = kMotionHeaderBytes + frames * motion_frame_bytes(joints);
  if (bytes.size() != expected) {
    return make_error("motion recording: " + std::to_string(bytes.size()) + " bytes, expected " +
                      std::to_string(expected) + " for " + std::to_string(frames) + " frames of " +
                      std::to_string(joints) + " joints (truncated or corrupt)");
  }
  std::vector<MotionFrame> out(frames);
  std::size_t at = kMotionHeaderBytes;
  for (MotionFrame& f : out) {
    f.time_s = get<double>(bytes, at);
    at += sizeof(double);
    f.joints.resize(joints);
    for (JointSample& j : f.joints) {
      j.position_world_m = {get<float>(bytes, at), get<float>(bytes, at + 4),
                            get<float>(bytes, at + 8)};
      const float x = static_cast<float>(get<std::int16_t>(bytes, at + 12)) / 32767.0f;
      const float y = static_cast<float>(get<std::int16_t>(bytes, at + 14)) / 32767.0f;
      const float z = static_cast<float>(get<std::int16_t>(bytes, at + 16)) / 32767.0f;
      const float w = static_cast<float>(get<std::int16_t>(bytes, at + 18)) / 32767.0f;
      // Renormalising removes most of the quantisation error's effect on the length.
      j.rotation_world = glm::normalize(glm::quat(w, x, y, z));
      at += kMotionJointBytes;
    }
  }
  return out;
}

}  // namespace egoreach::db
