#pragma once
// The canonical humanoid joint set (SPEC section 2) and the mapping from a rig's own
// joint names to it, through an alias table covering the rigs in use: the two rigs of
// the motion-capture fixtures, CMU, Mixamo, MakeHuman and VRM/Unity humanoid.

#include <array>
#include <optional>
#include <string_view>

#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach {

enum class HumanoidJoint : int {
  kHips,
  kSpine,
  kChest,
  kNeck,
  kHead,
  kLeftShoulder,
  kLeftUpperArm,
  kLeftLowerArm,
  kLeftHand,
  kRightShoulder,
  kRightUpperArm,
  kRightLowerArm,
  kRightHand,
  kLeftUpperLeg,
  kLeftLowerLeg,
  kLeftFoot,
  kRightUpperLeg,
  kRightLowerLeg,
  kRightFoot,
  kCount
};
inline constexpr int kHumanoidJointCount = static_cast<int>(HumanoidJoint::kCount);

// "Hips", "LeftUpperArm", ...: the canonical spelling.
std::string_view canonical_name(HumanoidJoint joint);
std::optional<HumanoidJoint> humanoid_joint_from_canonical_name(std::string_view name);

// Which rig joint plays each canonical role. A role may be missing (kNoJoint) except
// the ones the body model needs, which `map_humanoid` checks.
struct HumanoidMap {
  std::array<JointIndex, kHumanoidJointCount> joints;
  JointIndex operator[](HumanoidJoint joint) const { return joints[static_cast<int>(joint)]; }
  JointIndex& operator[](HumanoidJoint joint) { return joints[static_cast<int>(joint)]; }
};

// Maps a rig by its joint names (case-insensitive, ignoring separators and common
// prefixes such as "mixamorig:"). Fails, naming the missing roles, when Hips, Head, the
// upper and lower arms, hands, upper and lower legs or feet cannot be found.
Result<HumanoidMap> map_humanoid(const Skeleton& skeleton);

}  // namespace egoreach
