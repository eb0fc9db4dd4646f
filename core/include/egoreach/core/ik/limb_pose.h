#pragma once
// Writes a limb IK solution into a skeleton pose. Only local rotations change, so every
// bone keeps its length; joints between root and mid, or mid and end (twist joints such
// as MakeHuman's upperarm02 and lowerarm02), keep their local rotations, and the true
// joint positions from forward kinematics are used rather than assumed straight bones.
// Units: metres; frame: world.

#include <span>

#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/ik/limb_ik.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach {

// root is an ancestor of mid, mid an ancestor of end: e.g. RightArm, RightForeArm,
// RightHand (BVH) or upperarm01.R, lowerarm01.R, wrist.R (MakeHuman).
struct LimbChain {
  JointIndex root = kNoJoint;
  JointIndex mid = kNoJoint;
  JointIndex end = kNoJoint;
};

// The limb's bone lengths as the IK must use them: root->mid and mid->end distances of the
// joint positions in `global` (forward kinematics of the pose), through any twist joints.
struct LimbLengths {
  float upper_m = 0.0f;
  float lower_m = 0.0f;
};
LimbLengths measure_limb(std::span<const RigidTransform> global, const LimbChain& chain);

// Rotates chain.root so its mid joint lands on solution.mid_pos_m (the minimal rotation
// from the current root->mid direction, so the source twist about the bone is kept), then
// chain.mid so the end joint lands on solution.end_pos_m (likewise), then sets chain.end's
// GLOBAL rotation to end_global_rotation (hand orientation kept).
// Preconditions: `global` is the forward kinematics of `pose` (compute_global_transforms)
// at least for chain.root, its ancestors and the path root->end; the solution was computed
// with measure_limb's lengths for this pose, else mid and end land on the solution's
// directions at the skeleton's own distances.
// After the call, global is up to date for chain.root, every joint on the path from
// chain.root to chain.end, and chain.end itself; other descendants of chain.root (fingers,
// joints branching off the twist joints) are stale: run compute_global_transforms if you
// need them. Allocation-free.
void apply_limb_solution(const Skeleton& skeleton, const LimbChain& chain,
                         const LimbIkSolution& solution, glm::quat end_global_rotation, Pose& pose,
                         std::span<RigidTransform> global);

// The whole step for one limb: measures it in `global`, solves for the end joint's goal
// with the mid joint's current position as the swivel hint, and writes the solution with
// apply_limb_solution (same preconditions and postconditions). Allocation-free.
LimbIkSolution meet_limb_goal(const Skeleton& skeleton, const LimbChain& chain,
                              LimbIkSolver& solver, glm::vec3 end_goal_world_m,
                              glm::quat end_global_rotation, Pose& pose,
                              std::span<RigidTransform> global);

}  // namespace egoreach
