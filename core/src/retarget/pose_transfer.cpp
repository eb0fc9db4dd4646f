#include "egoreach/core/retarget/pose_transfer.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/gtx/quaternion.hpp>

namespace egoreach {
namespace {

using H = HumanoidJoint;

glm::quat frame_rotation(glm::vec3 up, glm::vec3 across) {
  const glm::vec3 u = glm::normalize(up);
  const glm::vec3 r = glm::normalize(across - glm::dot(across, u) * u);
  return glm::quat_cast(glm::mat3(r, u, glm::cross(r, u)));
}

int point_index(const BodyModel& body, std::string_view name) {
  for (std::size_t i = 0; i < body.points.size(); ++i) {
    if (body.points[i].name == name)
      return static_cast<int>(i);
  }
  return -1;
}

// The head's frame from its landmarks: up from the chin to the top, across the ears.
glm::quat head_frame(const BodyModel& body, const BodyState& state) {
  const auto p = [&](std::string_view name) {
    return state.point_pos_world_m[point_index(body, name)];
  };
  const glm::vec3 top = 0.5f * (p("headRight") + p("headLeft"));
  const glm::vec3 chin = 0.5f * (p("chinRight") + p("chinLeft"));
  return frame_rotation(top - chin, p("earRight") - p("earLeft"));
}

float leg_length(const BodyState& state) {
  const auto p = [&](H j) { return state.humanoid_pos_world_m[static_cast<int>(j)]; };
  return glm::distance(p(H::kRightUpperLeg), p(H::kRightLowerLeg)) +
         glm::distance(p(H::kRightLowerLeg), p(H::kRightFoot));
}

}  // namespace

PoseTransfer::PoseTransfer(const Skeleton& source, const BodyModel& source_body,
                           const Skeleton& target, const BodyModel& target_body,
                           const Pose& target_rest)
    : target_(target),
      source_body_(source_body),
      target_body_(target_body),
      target_rest_(target_rest),
      target_global_(target.joint_count()),
      target_state_(target_body) {
  refresh(target_rest_);
  // Leg lengths do not depend on the pose: measure the source once in its rest pose.
  const Pose source_rest = make_rest_pose(source);
  std::vector<RigidTransform> source_global(source.joint_count());
  compute_global_transforms(source, source_rest, source_global);
  BodyState source_state(source_body);
  source_state.update(source_body, source_global);
  scale_ = leg_length(target_state_) / std::max(leg_length(source_state), 1e-3f);
}

void PoseTransfer::refresh(const Pose& pose) {
  compute_global_transforms(target_, pose, target_global_);
  target_state_.update(target_body_, target_global_);
}

void PoseTransfer::aim(JointIndex joint, glm::vec3 target_dir_now, glm::vec3 wanted_dir,
                       Pose& pose) {
  if (glm::length(target_dir_now) < 1e-6f || glm::length(wanted_dir) < 1e-6f)
    return;
  const glm::quat turn = glm::rotation(glm::normalize(target_dir_now), glm::normalize(wanted_dir));
  set_global_rotation(target_, target_global_, joint, turn * target_global_[joint].rotation, pose);
  refresh(pose);
}

std::span<const RigidTransform> PoseTransfer::transfer(const BodyState& source_state, Pose& pose) {
  std::copy(target_rest_.local_rotations.begin(), target_rest_.local_rotations.end(),
            pose.local_rotations.begin());
  std::copy(target_rest_.local_translations_m.begin(), target_rest_.local_translations_m.end(),
            pose.local_translations_m.begin());
  refresh(pose);

  const HumanoidMap& map = target_body_.humanoid;
  const auto src = [&](H j) { return source_state.humanoid_pos_world_m[static_cast<int>(j)]; };
  const auto tgt = [&](H j) { return target_state_.humanoid_pos_world_m[static_cast<int>(j)]; };
  const auto has = [&](H j) { return map[j] != kNoJoint && source_body_.humanoid[j] != kNoJoint; };

  // Hips: position scaled by the leg lengths, orientation by the hips frame.
  const JointIndex root = 0;
  pose.local_translations_m[root] += src(H::kHips) * scale_ - tgt(H::kHips);
  refresh(pose);
  const auto align_frame = [&](H role, glm::quat wanted, glm::quat now) {
    const JointIndex joint = map[role];
    set_global_rotation(target_, target_global_, joint,
                        wanted * glm::conjugate(now) * target_global_[joint].rotation, pose);
    refresh(pose);
  };
  align_frame(H::kHips,
              frame_rotation(src(H::kChest) - src(H::kHips),
                             src(H::kRightUpperLeg) - src(H::kLeftUpperLeg)),
              frame_rotation(tgt(H::kChest) - tgt(H::kHips),
                             tgt(H::kRightUpperLeg) - tgt(H::kLeftUpperLeg)));

  const auto aim_bone = [&](H joint, H child) {
    if (!has(joint) || !has(child))
      return;
    aim(map[joint], tgt(child) - tgt(joint), src(child) - src(joint), pose);
  };
  aim_bone(H::kSpine, H::kChest);
  const H chest_up = has(H::kNeck) ? H::kNeck : H::kHead;
  align_frame(H::kChest,
              frame_rotation(src(chest_up) - src(H::kChest),
                             src(H::kRightUpperArm) - src(H::kLeftUpperArm)),
              frame_rotation(tgt(chest_up) - tgt(H::kChest),
                             tgt(H::kRightUpperArm) - tgt(H::kLeftUpperArm)));
  aim_bone(H::kNeck, H::kHead);
  align_frame(H::kHead, head_frame(source_body_, source_state),
              head_frame(target_body_, target_state_));

  aim_bone(H::kLeftShoulder, H::kLeftUpperArm);
  aim_bone(H::kRightShoulder, H::kRightUpperArm);
  aim_bone(H::kLeftUpperArm, H::kLeftLowerArm);
  aim_bone(H::kRightUpperArm, H::kRightLowerArm);
  aim_bone(H::kLeftLowerArm, H::kLeftHand);
  aim_bone(H::kRightLowerArm, H::kRightHand);
  aim_bone(H::kLeftUpperLeg, H::kLeftLowerLeg);
  aim_bone(H::kRightUpperLeg, H::kRightLowerLeg);
  aim_bone(H::kLeftLowerLeg, H::kLeftFoot);
  aim_bone(H::kRightLowerLeg, H::kRightFoot);
  for (int e = 0; e < kEffectorCount; ++e) {
    aim(target_body_.effectors[e].joint, target_state_.effector_axis_world_m[e],
        source_state.effector_axis_world_m[e], pose);
  }
  return target_global_;
}

}  // namespace egoreach
