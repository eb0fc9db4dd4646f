#pragma once
// The crude body surface of SPEC section 3: the trunk and head as a triangle mesh whose
// vertices are attached to skeleton joints, the limbs as capsules, and each end
// effector's own surface (a capsule along the hand or foot), so that a touch is v = 0.
//
// Frames and units: every offset is in the frame of the joint it is attached to, in
// metres. A body is built once (from a calibration or from the skeleton's proportions,
// see body_builder.h) and then follows any pose of its skeleton (body_state.h).

#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "egoreach/core/skeleton/humanoid.h"
#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach {

enum class Effector : int { kLeftHand, kRightHand, kLeftFoot, kRightFoot };
inline constexpr int kEffectorCount = 4;
inline constexpr std::array<Effector, kEffectorCount> kAllEffectors = {
    Effector::kLeftHand, Effector::kRightHand, Effector::kLeftFoot, Effector::kRightFoot};
const char* effector_name(Effector effector);  // "LeftHand", "RightHand", ...

struct SurfacePoint {
  std::string name;  // a landmark name of surface_landmarks.h, e.g. "chestRight"
  JointIndex joint;
  glm::vec3 offset_joint_m;
  HumanoidJoint role;  // the canonical joint whose kinematic path the point belongs to
};

// Wound so that (b - a) x (c - a) points out of the body.
struct SurfaceTriangle {
  std::array<int, 3> points;
  // How deep beneath the face a point still counts as inside the body, at each corner and
  // linear in between (triangle_batch.h): a share of the body's thickness there, at most
  // 8 cm, measured when the body is built. 0: no inside (a penetration is then found only
  // within the hand's radius of the surface).
  std::array<float, 3> inside_depth_m{};
};

// A limb segment from `start_joint` to `end_joint` (its child), thickened by a radius.
struct LimbCapsule {
  std::string name;
  JointIndex start_joint;
  JointIndex end_joint;
  HumanoidJoint role;  // the limb segment's canonical joint (e.g. kRightLowerArm)
  float radius_m;
};

// An end effector's own surface: a capsule from its joint (wrist, ankle) to its tip
// (knuckles, toes). The IK goal is the point at `goal_fraction` along the axis (the palm
// centre), and every distance to the body is measured from this capsule's surface.
struct EffectorShape {
  JointIndex joint;           // Hand / Foot joint
  glm::vec3 axis_joint_m;     // joint -> tip, in the joint's frame
  float goal_fraction;        // position of the IK goal along the axis
  float radius_m;             // half the hand's (foot's) thickness
  JointIndex limb_root;       // UpperArm / UpperLeg
  JointIndex limb_mid;        // LowerArm / LowerLeg
  std::vector<int> elements;  // the body elements it is encoded against (not its own limb)
};

struct BodyModel {
  HumanoidMap humanoid;
  std::vector<SurfacePoint> points;
  std::vector<SurfaceTriangle> triangles;
  std::vector<LimbCapsule> capsules;
  std::array<EffectorShape, kEffectorCount> effectors;

  // Elements are numbered triangles first, then capsules.
  int element_count() const { return static_cast<int>(triangles.size() + capsules.size()); }
  bool is_triangle(int element) const { return element < static_cast<int>(triangles.size()); }
  const EffectorShape& effector(Effector e) const { return effectors[static_cast<int>(e)]; }
  // The canonical joint an element hangs from (for the kinematic path normalisation).
  HumanoidJoint element_role(int element) const;
};

}  // namespace egoreach
