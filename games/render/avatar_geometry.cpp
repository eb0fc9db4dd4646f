#include "render/avatar_geometry.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "render/palette.h"

namespace egoreach::render {
namespace {

bool is_arm(HumanoidJoint role) {
  return role == HumanoidJoint::kLeftUpperArm || role == HumanoidJoint::kLeftLowerArm ||
         role == HumanoidJoint::kRightUpperArm || role == HumanoidJoint::kRightLowerArm;
}

glm::vec3 any_perpendicular(glm::vec3 axis) {
  const glm::vec3 helper =
      std::abs(axis.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  return glm::normalize(glm::cross(axis, helper));
}

}  // namespace

AvatarGeometry::AvatarGeometry(const Skeleton& skeleton, const BodyModel& body) {
  std::vector<RigidTransform> rest(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, make_rest_pose(skeleton), rest);
  const auto pos = [&](HumanoidJoint j) { return rest[body.humanoid[j]].translation_m; };
  const glm::vec3 up = glm::normalize(pos(HumanoidJoint::kHead) - pos(HumanoidJoint::kHips));
  const glm::vec3 to_right = pos(HumanoidJoint::kRightUpperArm) - pos(HumanoidJoint::kLeftUpperArm);
  for (const Effector hand : {Effector::kLeftHand, Effector::kRightHand}) {
    const EffectorShape& shape = body.effector(hand);
    const glm::quat r = rest[shape.joint].rotation;
    const glm::vec3 axis = glm::normalize(r * shape.axis_joint_m);
    // The midline is to the right of the left hand and to the left of the right one.
    const glm::vec3 medial = glm::normalize(hand == Effector::kLeftHand ? to_right : -to_right);
    // Hanging (axis along the trunk): the palm faces the thigh; held out: it faces down.
    glm::vec3 normal = std::abs(glm::dot(axis, up)) > 0.7f ? medial : -up;
    normal -= glm::dot(normal, axis) * axis;
    normal = glm::length(normal) > 1e-4f ? glm::normalize(normal) : any_perpendicular(axis);
    // A right hand hanging with its palm medial has its thumb forward; a left one mirrors it.
    const glm::vec3 thumb =
        hand == Effector::kRightHand ? glm::cross(axis, normal) : glm::cross(normal, axis);
    HandFrame& f = hands_[hand == Effector::kLeftHand ? 0 : 1];
    f.palm_normal_joint = glm::conjugate(r) * normal;
    f.thumb_side_joint = glm::conjugate(r) * thumb;
  }
}

void AvatarGeometry::append(const BodyModel& body, const BodyState& state,
                            std::span<const RigidTransform> global, DrawList& out) const {
  for (const SurfaceTriangle& t : body.triangles) {
    const auto p = [&](int k) {
      return state.point_pos_world_m[static_cast<std::size_t>(t.points[k])];
    };
    const HumanoidJoint role = body.points[static_cast<std::size_t>(t.points[0])].role;
    const bool head = role == HumanoidJoint::kHead || role == HumanoidJoint::kNeck;
    out.add_triangle(p(0), p(1), p(2), head ? palette::kSkin : palette::kShirt);
  }
  for (std::size_t c = 0; c < body.capsules.size(); ++c) {
    const LimbCapsule& limb = body.capsules[c];
    out.add_capsule(state.capsule_start_world_m[c], state.capsule_end_world_m[c], limb.radius_m,
                    is_arm(limb.role) ? palette::kShirt : palette::kTrousers);
  }
  for (const Effector foot : {Effector::kLeftFoot, Effector::kRightFoot}) {
    const int i = static_cast<int>(foot);
    const glm::vec3 base = state.effector_base_world_m[i];
    out.add_capsule(base, base + state.effector_axis_world_m[i], body.effector(foot).radius_m,
                    palette::kShoe);
  }
  append_hand(body, state, global, Effector::kLeftHand, out);
  append_hand(body, state, global, Effector::kRightHand, out);
}

void AvatarGeometry::append_hand(const BodyModel& body, const BodyState& state,
                                 std::span<const RigidTransform> global, Effector hand,
                                 DrawList& out) const {
  const int i = static_cast<int>(hand);
  const EffectorShape& shape = body.effector(hand);
  const glm::vec3 wrist = state.effector_base_world_m[i];
  const glm::vec3 along = state.effector_axis_world_m[i];  // wrist -> fingertips
  const float length = glm::length(along);
  if (!(length > 1e-4f))
    return;
  const glm::vec3 axis = along / length;
  const glm::quat r = global[shape.joint].rotation;
  const HandFrame& f = hand_frame(hand);
  // The joint's frame, squared up against the capsule's axis.
  glm::vec3 normal = r * f.palm_normal_joint;
  normal = glm::normalize(normal - glm::dot(normal, axis) * axis);
  const glm::vec3 side = glm::dot(r * f.thumb_side_joint, glm::cross(axis, normal)) >= 0.0f
                             ? glm::cross(axis, normal)
                             : -glm::cross(axis, normal);
  // The thickness is the capsule's (so contacts look right); the palm is as wide as four
  // fingers and reaches 55 % of the way to the fingertips.
  const float radius = shape.radius_m;
  const float palm_length = 0.55f * length;
  const float half_width = 0.24f * length;
  const glm::vec3 palm_centre = wrist + axis * (0.5f * palm_length);
  const glm::mat3 basis(glm::cross(axis, normal), axis, normal);  // right-handed
  out.add_box(palm_centre, glm::quat_cast(basis), {half_width, 0.5f * palm_length, 0.8f * radius},
              palette::kSkin);
  const float finger_radius = 0.42f * radius;
  const glm::vec3 knuckles = wrist + axis * palm_length;
  for (int k = 0; k < 4; ++k) {
    // Index finger on the thumb's side, the middle finger the longest.
    const float across = half_width * (0.75f - 0.5f * static_cast<float>(k));
    const float finger = (k == 1 ? 0.45f : k == 3 ? 0.32f : 0.40f) * length;
    const glm::vec3 base = knuckles + side * across;
    const glm::vec3 tip = base + axis * std::min(finger, length - palm_length);
    out.add_capsule(base, tip, finger_radius, palette::kSkin);
  }
  const glm::vec3 thumb_base = wrist + axis * (0.2f * length) + side * (0.8f * half_width);
  const glm::vec3 thumb_tip =
      thumb_base + glm::normalize(axis + 0.7f * side + 0.4f * normal) * (0.32f * length);
  out.add_capsule(thumb_base, thumb_tip, 1.1f * finger_radius, palette::kSkin);
}

}  // namespace egoreach::render
