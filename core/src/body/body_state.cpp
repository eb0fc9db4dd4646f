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

BodyState::BodyState(const BodyModel& body)
    : point_pos_world_m(body.points.size()),
      triangle_frames(body.triangles.size()),
      capsule_start_world_m(body.capsules.size()),
      capsule_end_world_m(body.capsules.size()),
      capsule_frames(body.capsules.size()) {
  triangle_batch.resize(static_cast<int>(body.triangles.size()));
}

void BodyState::update(const BodyModel& body, std::span<const RigidTransform> global) {
  for (std::size_t i = 0; i < body.points.size(); ++i) {
    const SurfacePoint& point = body.points[i];
    point_pos_world_m[i] = global[point.joint].apply(point.offset_joint_m);
  }
  for (std::size_t t = 0; t < body.triangles.size(); ++t) {
    const auto& idx = body.triangles[t].points;
    const glm::vec3 a = point_pos_world_m[idx[0]];
    const glm::vec3 b = point_pos_world_m[idx[1]];
    const glm::vec3 c = point_pos_world_m[idx[2]];
    triangle_batch.set(static_cast<int>(t), a, b, c);
    const glm::vec3 ab = b - a;
    const glm::vec3 ac = c - a;
    const glm::vec3 normal = safe_normalize(glm::cross(ab, ac), {0.0f, 0.0f, 1.0f});
    const glm::vec3 edge = safe_normalize(ab, {1.0f, 0.0f, 0.0f});
    triangle_frames[t] = glm::mat3(edge, glm::cross(normal, edge), normal);
  }
  for (int h = 0; h < kHumanoidJointCount; ++h) {
    const JointIndex joint = body.humanoid.joints[h];
    humanoid_pos_world_m[h] = joint == kNoJoint ? glm::vec3(0.0f) : global[joint].translation_m;
  }

  // Capsule frames follow the trunk: the trunk frame (right, down, forward) turned by the
  // minimal rotation that takes "down" onto the capsule axis. It is the same on any rig
  // (no joint-local axes involved) and singular only for a limb pointing straight up
  // along the trunk, a pose outside a seated patient's reach space.
  const auto pos = [&](HumanoidJoint j) { return humanoid_pos_world_m[static_cast<int>(j)]; };
  const glm::vec3 up =
      safe_normalize(pos(HumanoidJoint::kChest) - pos(HumanoidJoint::kHips), {0.0f, 1.0f, 0.0f});
  const glm::vec3 across = pos(HumanoidJoint::kRightUpperArm) - pos(HumanoidJoint::kLeftUpperArm);
  const glm::vec3 right =
      safe_normalize(across - glm::dot(across, up) * up, glm::vec3(-1.0f, 0.0f, 0.0f));
  const glm::vec3 down = -up;
  for (std::size_t c = 0; c < body.capsules.size(); ++c) {
    const LimbCapsule& capsule = body.capsules[c];
    capsule_start_world_m[c] = global[capsule.start_joint].translation_m;
    capsule_end_world_m[c] = global[capsule.end_joint].translation_m;
    const glm::vec3 axis = safe_normalize(capsule_end_world_m[c] - capsule_start_world_m[c], down);
    // Re-orthonormalised: near the singular direction the rotation's float error grows.
    const glm::vec3 turned_right = rotate_minimally(down, axis, right, right);
    const glm::vec3 first = safe_normalize(turned_right - glm::dot(turned_right, axis) * axis,
                                           glm::cross(axis, glm::vec3(0.0f, 0.0f, 1.0f)));
    capsule_frames[c] = glm::mat3(first, axis, glm::cross(first, axis));
  }

  for (int e = 0; e < kEffectorCount; ++e) {
    const EffectorShape& shape = body.effectors[e];
    effector_base_world_m[e] = global[shape.joint].translation_m;
    effector_axis_world_m[e] = global[shape.joint].rotation * shape.axis_joint_m;
  }
}

}  // namespace egoreach
