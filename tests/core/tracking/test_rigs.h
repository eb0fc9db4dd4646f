#pragma once
// Rigs the tracking tests refuse or probe: a humanoid whose arms hang from the hips, so that
// it has every role the body model needs but no chest.

#include <string>

#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach::test {

inline Skeleton chestless_rig() {
  Skeleton rig;
  const JointIndex root = rig.add_joint("Hips", kNoJoint, {0, 1, 0});
  rig.add_joint("Head", root, {0, 0.7f, 0});
  for (const float side : {1.0f, -1.0f}) {
    const std::string prefix = side > 0 ? "Left" : "Right";
    const JointIndex upper = rig.add_joint(prefix + "UpperArm", root, {side * 0.2f, 0.45f, 0});
    const JointIndex lower = rig.add_joint(prefix + "LowerArm", upper, {0, -0.3f, 0});
    rig.add_joint(prefix + "Hand", lower, {0, -0.25f, 0});
    const JointIndex thigh = rig.add_joint(prefix + "UpperLeg", root, {side * 0.1f, 0, 0});
    const JointIndex shin = rig.add_joint(prefix + "LowerLeg", thigh, {0, -0.45f, 0});
    rig.add_joint(prefix + "Foot", shin, {0, -0.45f, 0});
  }
  return rig;
}

}  // namespace egoreach::test
