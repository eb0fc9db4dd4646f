#include "egoreach/core/body/body_builder.h"

#include <algorithm>
#include <utility>

#include <glm/geometric.hpp>

#include "inside_depth.h"

namespace egoreach {
namespace {

using H = HumanoidJoint;

// Ratios of the anthropometric default body, relative to half the distance between the
// shoulder joints (w_s) or the hip joints (w_h). Chosen against the two calibrated bodies
// of ../shared/mocap (chest surface ~12 cm in front of the chest joint, head radius
// ~9 cm, upper arm radius ~4 cm for w_s ~ 18 cm) and Drillis & Contini's segment ratios.
constexpr float kChestHalfWidth = 0.6f, kChestDepth = 0.65f;
constexpr float kAbdomenHalfWidth = 0.5f, kAbdomenDepth = 0.75f;
constexpr float kHipHalfWidth = 0.9f, kHipDepth = 1.2f;
constexpr float kLoinHalfWidth = 0.5f, kLoinDepth = 0.8f, kLoinUpDepth = 0.9f;
constexpr float kHeadRadius = 0.55f;
constexpr float kUpperArmRadius = 0.22f, kForearmRadius = 0.16f;
constexpr float kThighRadius = 0.33f, kShinRadius = 0.25f;
// The hand's own capsule reaches the fingertips (hand length 0.108 H against a forearm
// of 0.146 H in Drillis & Contini's ratios), so that a fingertip on the mouth is a touch;
// thickness 0.08 forearm lengths; the IK goal (palm centre) at 40 % of the hand's length.
constexpr float kHandLengthPerForearm = 0.74f, kHandRadiusPerForearm = 0.08f;
constexpr float kHandGoalFraction = 0.4f;
constexpr float kFootLengthPerShin = 0.3f, kFootRadiusPerFootLength = 0.25f;

bool is_mesh(const Landmark& landmark) {
  return landmark.kind == LandmarkKind::kMeshPoint;
}

Status check_roles(const HumanoidMap& map) {
  std::string missing;
  for (H role :
       {H::kHips, H::kSpine, H::kChest, H::kHead, H::kLeftUpperArm, H::kLeftLowerArm, H::kLeftHand,
        H::kRightUpperArm, H::kRightLowerArm, H::kRightHand, H::kLeftUpperLeg, H::kLeftLowerLeg,
        H::kLeftFoot, H::kRightUpperLeg, H::kRightLowerLeg, H::kRightFoot}) {
    if (map[role] == kNoJoint)
      missing += (missing.empty() ? "" : ", ") + std::string(canonical_name(role));
  }
  if (!missing.empty())
    return make_error("the skeleton has no joint for: " + missing);
  return {};
}

// The child of `joint` farthest from it in the rest pose, or kNoJoint.
JointIndex longest_child(const Skeleton& skeleton, JointIndex joint) {
  JointIndex best = kNoJoint;
  float best_length = 0.0f;
  for (JointIndex j = joint + 1; j < skeleton.joint_count(); ++j) {
    if (skeleton.parent(j) != joint)
      continue;
    const float length = glm::length(skeleton.rest_offset_m(j));
    if (length > best_length) {
      best_length = length;
      best = j;
    }
  }
  return best;
}

EffectorShape make_effector(const Skeleton& skeleton, std::span<const RigidTransform> global,
                            const HumanoidMap& map, H root, H mid, H end, bool is_hand) {
  EffectorShape shape;
  shape.joint = map[end];
  shape.limb_root = map[root];
  shape.limb_mid = map[mid];
  const glm::vec3 end_pos = global[shape.joint].translation_m;
  const float segment_m = glm::length(end_pos - global[shape.limb_mid].translation_m);
  // The direction to the tip: towards the hand's (foot's) longest child, otherwise the
  // continuation of the limb segment.
  glm::vec3 axis_dir_joint;
  const JointIndex child = longest_child(skeleton, shape.joint);
  if (child != kNoJoint) {
    axis_dir_joint = glm::normalize(skeleton.rest_offset_m(child));
  } else {
    axis_dir_joint = global[shape.joint].apply_inverse(
        end_pos + (end_pos - global[shape.limb_mid].translation_m));
    axis_dir_joint = glm::normalize(axis_dir_joint);
  }
  if (is_hand) {
    shape.axis_joint_m = axis_dir_joint * (kHandLengthPerForearm * segment_m);
    shape.radius_m = kHandRadiusPerForearm * segment_m;
    shape.goal_fraction = kHandGoalFraction;
  } else {
    const float foot_length = child != kNoJoint ? glm::length(skeleton.rest_offset_m(child))
                                                : kFootLengthPerShin * segment_m;
    shape.axis_joint_m = axis_dir_joint * foot_length;
    shape.radius_m = kFootRadiusPerFootLength * foot_length;
    shape.goal_fraction = 0.0f;  // the ankle itself is the goal
  }
  return shape;
}

// Everything but the points: triangles (oriented outwards), capsules, effectors.
Result<BodyModel> assemble(const Skeleton& skeleton, std::span<const RigidTransform> global,
                           BodyModel body, const std::array<float, kLandmarkCount>& radii_m) {
  const HumanoidMap& map = body.humanoid;
  std::vector<glm::vec3> world(body.points.size());
  glm::vec3 head_centroid(0.0f), trunk_centroid(0.0f);
  int head_count = 0, trunk_count = 0;
  for (std::size_t i = 0; i < body.points.size(); ++i) {
    world[i] = global[body.points[i].joint].apply(body.points[i].offset_joint_m);
    if (body.points[i].role == H::kHead) {
      head_centroid += world[i];
      ++head_count;
    } else {
      trunk_centroid += world[i];
      ++trunk_count;
    }
  }
  head_centroid /= static_cast<float>(std::max(head_count, 1));
  trunk_centroid /= static_cast<float>(std::max(trunk_count, 1));

  // Landmark index -> point index (limb-radius landmarks have no point).
  std::array<int, kLandmarkCount> point_of{};
  for (int i = 0, p = 0; i < kLandmarkCount; ++i)
    point_of[i] = is_mesh(landmarks()[i]) ? p++ : -1;

  for (const auto& tri : landmark_mesh()) {
    SurfaceTriangle triangle{{point_of[tri[0]], point_of[tri[1]], point_of[tri[2]]}};
    const glm::vec3 a = world[triangle.points[0]];
    const glm::vec3 b = world[triangle.points[1]];
    const glm::vec3 c = world[triangle.points[2]];
    const bool head = body.points[triangle.points[0]].role == H::kHead;
    const glm::vec3 inside = head ? head_centroid : trunk_centroid;
    if (glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f - inside) < 0.0f) {
      std::swap(triangle.points[1], triangle.points[2]);
    }
    body.triangles.push_back(triangle);
  }
  measure_inside_depths(world, body);

  const struct {
    const char* name;
    H start, end;
    const char* radius_landmark;
  } limbs[] = {
      {"RightUpperArm", H::kRightUpperArm, H::kRightLowerArm, "armRight"},
      {"RightLowerArm", H::kRightLowerArm, H::kRightHand, "foreRight"},
      {"LeftUpperArm", H::kLeftUpperArm, H::kLeftLowerArm, "armLeft"},
      {"LeftLowerArm", H::kLeftLowerArm, H::kLeftHand, "foreLeft"},
      {"RightUpperLeg", H::kRightUpperLeg, H::kRightLowerLeg, "thighRight"},
      {"RightLowerLeg", H::kRightLowerLeg, H::kRightFoot, "shinRight"},
      {"LeftUpperLeg", H::kLeftUpperLeg, H::kLeftLowerLeg, "thighLeft"},
      {"LeftLowerLeg", H::kLeftLowerLeg, H::kLeftFoot, "shinLeft"},
  };
  for (const auto& limb : limbs) {
    const float radius = radii_m[*landmark_index(limb.radius_landmark)];
    body.capsules.push_back({limb.name, map[limb.start], map[limb.end], limb.start, radius});
  }

  body.effectors[static_cast<int>(Effector::kLeftHand)] =
      make_effector(skeleton, global, map, H::kLeftUpperArm, H::kLeftLowerArm, H::kLeftHand, true);
  body.effectors[static_cast<int>(Effector::kRightHand)] = make_effector(
      skeleton, global, map, H::kRightUpperArm, H::kRightLowerArm, H::kRightHand, true);
  body.effectors[static_cast<int>(Effector::kLeftFoot)] =
      make_effector(skeleton, global, map, H::kLeftUpperLeg, H::kLeftLowerLeg, H::kLeftFoot, false);
  body.effectors[static_cast<int>(Effector::kRightFoot)] = make_effector(
      skeleton, global, map, H::kRightUpperLeg, H::kRightLowerLeg, H::kRightFoot, false);

  // An effector is never encoded against its own limb chain.
  for (EffectorShape& shape : body.effectors) {
    for (int e = 0; e < body.element_count(); ++e) {
      if (!body.is_triangle(e)) {
        const LimbCapsule& capsule = body.capsules[e - body.triangles.size()];
        if (capsule.start_joint == shape.limb_root || capsule.start_joint == shape.limb_mid)
          continue;
      }
      shape.elements.push_back(e);
    }
  }
  return body;
}

Result<std::vector<RigidTransform>> globals_with_map(const Skeleton& skeleton, const Pose& pose,
                                                     BodyModel& body) {
  auto map = map_humanoid(skeleton);
  if (!map)
    return Error{map.error()};
  body.humanoid = map.value();
  if (Status roles = check_roles(body.humanoid); !roles)
    return Error{roles.error()};
  std::vector<RigidTransform> global(skeleton.joint_count());
  compute_global_transforms(skeleton, pose, global);
  return global;
}

}  // namespace

Result<BodyModel> build_body_from_calibration(const Skeleton& skeleton, const Pose& pose,
                                              const BodyCalibration& calibration) {
  BodyModel body;
  auto global = globals_with_map(skeleton, pose, body);
  if (!global)
    return Error{global.error()};
  const auto& g = global.value();

  // World-format landmarks are measured in the character's rest pose with its own hips
  // position: move them onto this skeleton's hips.
  glm::vec3 shift(0.0f);
  if (calibration.format == BodyCalibration::Format::kWorld && calibration.hips_position_m) {
    shift = g[body.humanoid[H::kHips]].translation_m - *calibration.hips_position_m;
  }
  for (int i = 0; i < kLandmarkCount; ++i) {
    const Landmark& landmark = landmarks()[i];
    if (!is_mesh(landmark))
      continue;
    JointIndex joint = body.humanoid[landmark.role];
    if (calibration.format == BodyCalibration::Format::kJointRelative) {
      // Offsets are in a specific joint's frame: the one the calibration names, when the
      // rig has it.
      if (!landmark.calibration_joint.empty()) {
        const JointIndex named = skeleton.find(landmark.calibration_joint);
        if (named != kNoJoint)
          joint = named;
      }
      body.points.push_back(
          {std::string(landmark.name), joint, calibration.positions_m[i], landmark.role});
    } else {
      const glm::vec3 world = calibration.positions_m[i] + shift;
      body.points.push_back(
          {std::string(landmark.name), joint, g[joint].apply_inverse(world), landmark.role});
    }
  }
  return assemble(skeleton, g, std::move(body), calibration.radii_m);
}

Result<BodyModel> build_body_from_proportions(const Skeleton& skeleton, const Pose& pose) {
  BodyModel body;
  auto global = globals_with_map(skeleton, pose, body);
  if (!global)
    return Error{global.error()};
  const auto& g = global.value();
  const auto pos = [&](H role) { return g[body.humanoid[role]].translation_m; };

  const glm::vec3 up = glm::normalize(pos(H::kChest) - pos(H::kHips));
  glm::vec3 right = pos(H::kRightUpperArm) - pos(H::kLeftUpperArm);
  const float ws = 0.5f * glm::length(right);
  right = glm::normalize(right - glm::dot(right, up) * up);
  const glm::vec3 forward = glm::cross(up, right);
  const float wh = 0.5f * glm::length(pos(H::kRightUpperLeg) - pos(H::kLeftUpperLeg));
  const float head_r = kHeadRadius * ws;
  // The head joint is at the skull's base: the skull's centre is above it.
  const glm::vec3 head_centre = pos(H::kHead) + up * (0.75f * head_r);
  const glm::vec3 chest = pos(H::kChest), spine = pos(H::kSpine), hips = pos(H::kHips);

  const auto at = [&](glm::vec3 origin, float r, float u, float f) {
    return origin + right * r + up * u + forward * f;
  };
  const auto head = [&](float r, float u, float f) {
    return at(head_centre, r * head_r, u * head_r, f * head_r);
  };
  BodyCalibration calibration;
  calibration.format = BodyCalibration::Format::kWorld;
  const auto set = [&](const char* name, glm::vec3 p) {
    calibration.positions_m[*landmark_index(name)] = p;
  };
  const auto set_radius = [&](const char* name, float r) {
    calibration.radii_m[*landmark_index(name)] = r;
  };
  // "Right" is the patient's right.
  set("chestRight", at(chest, kChestHalfWidth * ws, 0.0f, kChestDepth * ws));
  set("chestLeft", at(chest, -kChestHalfWidth * ws, 0.0f, kChestDepth * ws));
  set("abdomenRight", at(spine, kAbdomenHalfWidth * ws, 0.0f, kAbdomenDepth * ws));
  set("abdomenLeft", at(spine, -kAbdomenHalfWidth * ws, 0.0f, kAbdomenDepth * ws));
  set("abdomenUp", at(0.5f * (spine + chest), 0.0f, 0.0f, kAbdomenDepth * ws));
  set("hipRight", at(hips, kHipHalfWidth * wh, 0.0f, kHipDepth * wh));
  set("hipLeft", at(hips, -kHipHalfWidth * wh, 0.0f, kHipDepth * wh));
  set("loinRight", at(spine, kLoinHalfWidth * ws, 0.0f, -kLoinDepth * ws));
  set("loinLeft", at(spine, -kLoinHalfWidth * ws, 0.0f, -kLoinDepth * ws));
  set("loinUp", at(0.5f * (spine + chest), 0.0f, 0.0f, -kLoinUpDepth * ws));
  set("headRight", head(0.35f, 0.85f, 0.65f));
  set("headLeft", head(-0.35f, 0.85f, 0.65f));
  set("foreHead", head(0.0f, 0.55f, 0.95f));
  set("cheekRight", head(0.5f, -0.15f, 0.85f));
  set("cheekLeft", head(-0.5f, -0.15f, 0.85f));
  set("mouth", head(0.0f, -0.65f, 0.95f));
  set("chinRight", head(0.3f, -0.75f, 0.85f));
  set("chinLeft", head(-0.3f, -0.75f, 0.85f));
  set("earRight", head(0.85f, 0.0f, -0.3f));
  set("earLeft", head(-0.85f, 0.0f, -0.3f));
  set("backHeadRight", head(0.6f, 0.7f, -0.8f));
  set("backHeadLeft", head(-0.6f, 0.7f, -0.8f));
  set("backHead", head(0.0f, -0.3f, -1.0f));
  set_radius("armRight", kUpperArmRadius * ws);
  set_radius("armLeft", kUpperArmRadius * ws);
  set_radius("foreRight", kForearmRadius * ws);
  set_radius("foreLeft", kForearmRadius * ws);
  set_radius("thighRight", kThighRadius * ws);
  set_radius("thighLeft", kThighRadius * ws);
  set_radius("shinRight", kShinRadius * ws);
  set_radius("shinLeft", kShinRadius * ws);
  return build_body_from_calibration(skeleton, pose, calibration);
}

}  // namespace egoreach
