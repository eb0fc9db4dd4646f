#include "egoreach/core/body/body_state.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace egoreach {
namespace {

glm::vec3 safe_normalize(glm::vec3 v, glm::vec3 fallback) {
  const float length = glm::length(v);
  return length > 1e-9f ? v / length : fallback;
}

// v turned by the rotation taking unit vector `from` to unit vector `to` about their
// common normal (Rodrigues, applied to the vector: no matrix needed). `half_turn_axis`
// (a unit vector perpendicular to `from`) is the axis used when they are opposite.
glm::vec3 rotate_minimally(glm::vec3 from, glm::vec3 to, glm::vec3 v, glm::vec3 half_turn_axis) {
  const float c = glm::dot(from, to);
  if (c < -1.0f + 1e-6f)
    return 2.0f * glm::dot(half_turn_axis, v) * half_turn_axis - v;
  const glm::vec3 k = glm::cross(from, to);
  return v * c + glm::cross(k, v) + k * (glm::dot(k, v) / (1.0f + c));
}

}  // namespace

BodyState::BodyState(const BodyModel& body, Detail what)
    : detail(what),
      point_pos_world_m(body.points.size()),
      capsule_start_world_m(body.capsules.size()),
      capsule_end_world_m(body.capsules.size()) {
  triangle_batch.resize(static_cast<int>(body.triangles.size()));
  for (std::size_t t = 0; t < body.triangles.size(); ++t)
    triangle_batch.set_inside_depths(static_cast<int>(t), body.triangles[t].inside_depth_m);
  capsule_batch.resize(static_cast<int>(body.capsules.size()));
  if (has_frames()) {
    triangle_frames.resize(body.triangles.size());
    capsule_frames_.resize(body.capsules.size());
  }
}

void BodyState::update(const BodyModel& body, std::span<const RigidTransform> global) {
  for (std::size_t i = 0; i < body.points.size(); ++i) {
    const SurfacePoint& point = body.points[i];
    point_pos_world_m[i] = global[point.joint].apply(point.offset_joint_m);
  }
  for (std::size_t t = 0; t < body.triangles.size(); ++t) {
    const auto& idx = body.triangles[t].points;
    triangle_batch.set_corners(static_cast<int>(t), point_pos_world_m[idx[0]],
                               point_pos_world_m[idx[1]], point_pos_world_m[idx[2]]);
  }
  triangle_batch.prepare();
  for (int h = 0; h < kHumanoidJointCount; ++h) {
    const JointIndex joint = body.humanoid.joints[h];
    humanoid_pos_world_m[h] = joint == kNoJoint ? glm::vec3(0.0f) : global[joint].translation_m;
  }
  const auto pos = [&](HumanoidJoint j) { return humanoid_pos_world_m[static_cast<int>(j)]; };
  trunk_up_world_ =
      safe_normalize(pos(HumanoidJoint::kChest) - pos(HumanoidJoint::kHips), {0.0f, 1.0f, 0.0f});
  const glm::vec3 across = pos(HumanoidJoint::kRightUpperArm) - pos(HumanoidJoint::kLeftUpperArm);
  trunk_right_world_ = safe_normalize(across - glm::dot(across, trunk_up_world_) * trunk_up_world_,
                                      glm::vec3(-1.0f, 0.0f, 0.0f));
  for (std::size_t c = 0; c < body.capsules.size(); ++c) {
    capsule_start_world_m[c] = global[body.capsules[c].start_joint].translation_m;
    capsule_end_world_m[c] = global[body.capsules[c].end_joint].translation_m;
    capsule_batch.set(static_cast<int>(c), capsule_start_world_m[c], capsule_end_world_m[c],
                      body.capsules[c].radius_m);
  }
  for (int e = 0; e < kEffectorCount; ++e) {
    const EffectorShape& shape = body.effectors[e];
    effector_base_world_m[e] = global[shape.joint].translation_m;
    effector_axis_world_m[e] = global[shape.joint].rotation * shape.axis_joint_m;
  }
  if (has_frames())
    update_frames(body);
}

void BodyState::update_frames(const BodyModel& body) {
  for (std::size_t c = 0; c < body.capsules.size(); ++c)
    capsule_frames_[c] = compute_capsule_frame(static_cast<int>(c));
  for (std::size_t t = 0; t < body.triangles.size(); ++t) {
    const auto& idx = body.triangles[t].points;
    const glm::vec3 normal = triangle_batch.normal(static_cast<int>(t));
    const glm::vec3 edge =
        safe_normalize(point_pos_world_m[idx[1]] - point_pos_world_m[idx[0]], {1.0f, 0.0f, 0.0f});
    triangle_frames[t] = glm::mat3(edge, glm::cross(normal, edge), normal);
  }
}

glm::mat3 BodyState::capsule_frame(int c) const {
  return has_frames() ? capsule_frames_[c] : compute_capsule_frame(c);
}

glm::mat3 BodyState::compute_capsule_frame(int c) const {
  // The trunk frame (right, down, forward) turned by the minimal rotation that takes
  // "down" onto the capsule axis. It is the same on any rig (no joint-local axes involved)
  // and singular only for a limb pointing straight up along the trunk, a pose outside a
  // seated patient's reach space.
  const glm::vec3 down = -trunk_up_world_;
  const glm::vec3 right = trunk_right_world_;
  const glm::vec3 axis = safe_normalize(capsule_end_world_m[c] - capsule_start_world_m[c], down);
  // Re-orthonormalised: near the singular direction the rotation's float error grows.
  const glm::vec3 turned_right = rotate_minimally(down, axis, right, right);
  const glm::vec3 first = safe_normalize(turned_right - glm::dot(turned_right, axis) * axis,
                                         glm::cross(axis, glm::vec3(0.0f, 0.0f, 1.0f)));
  return glm::mat3(first, axis, glm::cross(first, axis));
}

}  // namespace egoreach
