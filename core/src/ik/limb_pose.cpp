#include "egoreach/core/ik/limb_pose.h"

#include <cassert>

#include <glm/geometric.hpp>

#include "minimal_rotation.h"

namespace egoreach {

namespace {

// Recomputes global[joint] and its ancestors below `top` (exclusive), top first, from
// `pose`. Recursion depth is the number of joints between them: a handful.
void refresh_path(const Skeleton& skeleton, const Pose& pose, JointIndex top, JointIndex joint,
                  std::span<RigidTransform> global) {
  if (joint == top) {
    return;
  }
  const JointIndex parent = skeleton.parent(joint);
  refresh_path(skeleton, pose, top, parent, global);
  const RigidTransform& p = global[parent];
  global[joint].rotation = p.rotation * pose.local_rotations[joint];
  global[joint].translation_m = p.apply(pose.local_translations_m[joint]);
}

// Rotates `joint` (a pivot) about its own position so that the point `follower_m`, a
// joint below it, moves in the direction of `target_m`, then refreshes the path down to
// `follower`.
void aim(const Skeleton& skeleton, JointIndex joint, JointIndex follower, glm::vec3 target_m,
         Pose& pose, std::span<RigidTransform> global) {
  const glm::vec3 pivot_m = global[joint].translation_m;
  const glm::vec3 current_m = global[follower].translation_m - pivot_m;
  const glm::vec3 wanted_m = target_m - pivot_m;
  const float current_length = glm::length(current_m);
  const float wanted_length = glm::length(wanted_m);
  if (current_length > 0.0f && wanted_length > 0.0f) {
    const glm::quat turn =
        detail::minimal_rotation(current_m / current_length, wanted_m / wanted_length);
    set_global_rotation(skeleton, global, joint, turn * global[joint].rotation, pose);
    const JointIndex parent = skeleton.parent(joint);
    const glm::quat parent_rotation =
        parent == kNoJoint ? glm::quat(1.0f, 0.0f, 0.0f, 0.0f) : global[parent].rotation;
    global[joint].rotation = parent_rotation * pose.local_rotations[joint];
  }
  refresh_path(skeleton, pose, joint, follower, global);
}

}  // namespace

LimbLengths measure_limb(std::span<const RigidTransform> global, const LimbChain& chain) {
  return {glm::distance(global[chain.root].translation_m, global[chain.mid].translation_m),
          glm::distance(global[chain.mid].translation_m, global[chain.end].translation_m)};
}

void apply_limb_solution(const Skeleton& skeleton, const LimbChain& chain,
                         const LimbIkSolution& solution, glm::quat end_global_rotation, Pose& pose,
                         std::span<RigidTransform> global) {
  assert(chain.root != chain.mid && chain.mid != chain.end);
  assert(skeleton.is_ancestor_or_self(chain.root, chain.mid));
  assert(skeleton.is_ancestor_or_self(chain.mid, chain.end));
  assert(static_cast<int>(global.size()) >= skeleton.joint_count());

  aim(skeleton, chain.root, chain.mid, solution.mid_pos_m, pose, global);
  refresh_path(skeleton, pose, chain.mid, chain.end, global);
  aim(skeleton, chain.mid, chain.end, solution.end_pos_m, pose, global);

  set_global_rotation(skeleton, global, chain.end, end_global_rotation, pose);
  global[chain.end].rotation =
      global[skeleton.parent(chain.end)].rotation * pose.local_rotations[chain.end];
}

LimbIkSolution meet_limb_goal(const Skeleton& skeleton, const LimbChain& chain,
                              LimbIkSolver& solver, glm::vec3 end_goal_world_m,
                              glm::quat end_global_rotation, Pose& pose,
                              std::span<RigidTransform> global) {
  const LimbLengths lengths = measure_limb(global, chain);
  LimbIkGoal goal;
  goal.root_pos_m = global[chain.root].translation_m;
  goal.upper_length_m = lengths.upper_m;
  goal.lower_length_m = lengths.lower_m;
  goal.goal_pos_m = end_goal_world_m;
  goal.swivel_hint_pos_m = global[chain.mid].translation_m;
  const LimbIkSolution solution = solver.solve(goal);
  apply_limb_solution(skeleton, chain, solution, end_global_rotation, pose, global);
  return solution;
}

}  // namespace egoreach
