// Frames to poses and back. Both directions walk the channels in file order, so any
// layout works, and allocate nothing.

#include <array>
#include <cassert>
#include <cmath>

#include "bvh_units.h"
#include "egoreach/core/motion/bvh.h"

namespace egoreach {
namespace {

// A joint's rotation channels in file order, with where their values sit in the frame.
struct RotationChannels {
  std::array<BvhChannel, 3> channels{};
  std::array<double, 3> degrees{};
  std::array<int, 3> value_index{};
  std::size_t count = 0;

  std::span<const BvhChannel> channel_span() const { return {channels.data(), count}; }
  std::span<const double> degree_span() const { return {degrees.data(), count}; }
};

RotationChannels rotation_channels_of(const BvhMotion& motion, JointIndex joint,
                                      std::span<const double> frame) {
  RotationChannels rotation;
  const std::vector<BvhChannel>& channels = motion.channels[joint];
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (!is_rotation_channel(channels[c]))
      continue;
    assert(rotation.count < 3);  // channels are distinct per joint
    const int index = motion.first_channel[joint] + static_cast<int>(c);
    rotation.channels[rotation.count] = channels[c];
    rotation.degrees[rotation.count] = frame[index];
    rotation.value_index[rotation.count] = index;
    ++rotation.count;
  }
  return rotation;
}

// Distance between two unit quaternions as rotations (q and -q are the same rotation).
float quaternion_distance(const glm::quat& a, const glm::quat& b) {
  return std::min(glm::length(a - b), glm::length(a + b));
}

constexpr float kRotationChangedDistance = 1e-7f;

}  // namespace

std::span<const double> BvhMotion::frame_values(int frame) const {
  assert(frame >= 0 && frame < frame_count);
  return {values.data() + static_cast<std::size_t>(frame) * channels_per_frame,
          static_cast<std::size_t>(channels_per_frame)};
}

std::span<double> BvhMotion::frame_values(int frame) {
  assert(frame >= 0 && frame < frame_count);
  return {values.data() + static_cast<std::size_t>(frame) * channels_per_frame,
          static_cast<std::size_t>(channels_per_frame)};
}

Pose BvhMotion::pose_at(int frame) const {
  Pose pose = make_rest_pose(skeleton);
  pose_at(frame, pose);
  return pose;
}

void BvhMotion::pose_at(int frame, Pose& pose) const {
  assert(pose.joint_count() == skeleton.joint_count());
  assert(static_cast<int>(pose.local_translations_m.size()) == skeleton.joint_count());
  const std::span<const double> frame_data = frame_values(frame);
  for (JointIndex j = 0; j < skeleton.joint_count(); ++j) {
    glm::vec3 translation_m = skeleton.rest_offset_m(j);
    const std::vector<BvhChannel>& joint_channels = channels[j];
    for (std::size_t c = 0; c < joint_channels.size(); ++c) {
      if (is_rotation_channel(joint_channels[c]))
        continue;
      translation_m[channel_axis(joint_channels[c])] = bvh_detail::file_value_to_metres(
          frame_data[first_channel[j] + static_cast<int>(c)], file_unit_to_m);
    }
    pose.local_translations_m[j] = translation_m;
    const RotationChannels rotation = rotation_channels_of(*this, j, frame_data);
    pose.local_rotations[j] = quat_from_bvh_euler(rotation.channel_span(), rotation.degree_span());
  }
}

void BvhMotion::set_pose(int frame, const Pose& pose) {
  assert(pose.joint_count() == skeleton.joint_count());
  const std::span<double> frame_data = frame_values(frame);
  for (JointIndex j = 0; j < skeleton.joint_count(); ++j) {
    const std::vector<BvhChannel>& joint_channels = channels[j];
    for (std::size_t c = 0; c < joint_channels.size(); ++c) {
      if (is_rotation_channel(joint_channels[c]))
        continue;
      double& value = frame_data[first_channel[j] + static_cast<int>(c)];
      const float wanted_m = pose.local_translations_m[j][channel_axis(joint_channels[c])];
      if (bvh_detail::file_value_to_metres(value, file_unit_to_m) != wanted_m) {
        value = static_cast<double>(wanted_m) / file_unit_to_m;
      }
    }
    const RotationChannels rotation = rotation_channels_of(*this, j, frame_data);
    if (rotation.count == 0)
      continue;
    const glm::quat current = quat_from_bvh_euler(rotation.channel_span(), rotation.degree_span());
    if (quaternion_distance(current, pose.local_rotations[j]) <= kRotationChangedDistance)
      continue;
    std::array<double, 3> degrees{};
    bvh_euler_from_quat(rotation.channel_span(), glm::dquat(pose.local_rotations[j]),
                        rotation.degree_span(), {degrees.data(), rotation.count});
    for (std::size_t r = 0; r < rotation.count; ++r) {
      frame_data[rotation.value_index[r]] = degrees[r];
    }
  }
}

}  // namespace egoreach
