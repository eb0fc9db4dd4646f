#pragma once
// True touches of the face made from the real recording: its signer's hand hovers in front
// of the mouth (closest gap ~4 cm between the hand's capsule and the crude body's face), so
// the limb IK brings the wrist onto the face along the hand's gap direction, the hand's
// orientation kept.

#include <span>
#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/egocentric/egocentric_coordinates.h"
#include "egoreach/core/ik/limb_pose.h"
#include "egoreach/core/skeleton/pose.h"

namespace egoreach::test {

inline float nearest_gap(const BodyModel& body, std::span<const RigidTransform> global,
                         Effector e) {
  BodyState state(body);
  state.update(body, global);
  EgocentricCoordinates c;
  encode_effector(body, state, e, {}, c);
  return c.nearest_gap_m;
}

// Turns `pose` into one where `hand` touches the face (gap within 0.1 mm), when its nearest
// element is a head triangle within max_gap_m and the arm can reach; false (pose unchanged
// or not a touch) otherwise.
inline bool touch_the_face(const Skeleton& skeleton, const BodyModel& body, Effector hand,
                           Pose& pose, float max_gap_m = 0.06f) {
  const EffectorShape& shape = body.effector(hand);
  std::vector<RigidTransform> global(skeleton.joint_count());
  compute_global_transforms(skeleton, pose, global);
  BodyState state(body);
  state.update(body, global);
  EgocentricCoordinates c;
  encode_effector(body, state, hand, {}, c);
  if (c.nearest_gap_m > max_gap_m || !body.is_triangle(c.nearest_element) ||
      body.element_role(c.nearest_element) != HumanoidJoint::kHead) {
    return false;
  }
  const ElementCoordinate nearest = c.at(c.nearest_element);
  const glm::vec3 direction = state.triangle_frames[nearest.element] * nearest.direction_local;
  const LimbChain chain{shape.limb_root, shape.limb_mid, shape.joint};
  LimbIkSolver solver;
  const LimbLengths lengths = measure_limb(global, chain);
  const LimbIkGoal goal{global[shape.limb_root].translation_m, lengths.upper_m, lengths.lower_m,
                        global[shape.joint].translation_m - direction * nearest.gap_m,
                        global[shape.limb_mid].translation_m};
  const LimbIkSolution solution = solver.solve(goal);
  if (!solution.reached)
    return false;
  apply_limb_solution(skeleton, chain, solution, global[shape.joint].rotation, pose, global);
  compute_global_transforms(skeleton, pose, global);
  return std::abs(nearest_gap(body, global, hand)) <= 1e-4f;
}

}  // namespace egoreach::test
