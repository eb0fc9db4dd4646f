#pragma once
// The reachable sphere (SPEC section 3, thesis 3.3): distorted arm (or leg) goals are kept
// inside the avatar's reachable sphere, and the distortion fades to the identity as the
// patient's REAL hand approaches the boundary of the patient's own sphere, so at full
// extension the virtual arm matches the real one (Porssut et al.: full extension exposes
// the distortion) and no target is placed where only a distorted arm could reach.
//
// Fade law. With r the distance from the real shoulder to the real hand, L the real arm
// length and b the band fraction (default 15 % of L), r0 = (1 - b) L:
//   w(r) = 1                    for r <= r0
//   w(r) = t^2 (3 - 2 t)        for r0 < r < L, t = (L - r) / (b L)   (smoothstep)
//   w(r) = 0                    for r >= L
// and the goal becomes  real + w (distorted - real).  w is monotonic and C1 (its slope is
// 0 at both band edges), so the virtual hand's velocity never jumps when the fade starts
// or ends: no visible pop. The band is wide enough (~9 cm on a 60 cm arm) that the fade
// itself is slow compared with the hand.
// Units: metres; frames: world (any common frame for the points of one sphere).

#include <glm/vec3.hpp>

namespace egoreach {

struct ReachLimit {
  // Width of the fade band as a fraction of arm length, in (0, 1].
  float fade_band_fraction = 0.15f;
};

// A reachable sphere: centre at the shoulder (or hip), radius the limb's length.
struct ReachSphere {
  glm::vec3 centre_world_m{0.0f};
  float radius_m = 0.0f;
};

// w(r) above, in [0, 1]. A non-positive arm length gives 0 (no distortion: the safe side).
float reach_fade_weight(const ReachLimit& limit, float real_reach_m, float arm_length_m);

// Everything the limit needs for one limb. The fade is driven by the patient's own body
// (patient_hand vs patient sphere); the blend and the clamp act on the avatar. When the
// avatar is the patient (no retargeting) undistorted_goal_world_m is the real hand and the
// two spheres are the same; when retargeting, undistorted_goal_world_m is the goal decoded
// on the avatar with D = identity, and the spheres differ.
struct ReachGoal {
  ReachSphere patient;                       // real shoulder, real arm length
  glm::vec3 patient_hand_world_m{0.0f};      // the tracked (real) hand or foot
  ReachSphere avatar;                        // avatar shoulder, avatar arm length
  glm::vec3 undistorted_goal_world_m{0.0f};  // on the avatar, D = identity
  glm::vec3 distorted_goal_world_m{0.0f};    // on the avatar, with D
};

// undistorted + w (distorted - undistorted), then projected onto the avatar's sphere when
// it lies outside (a goal never leaves the avatar's reach).
glm::vec3 limit_goal_to_reach(const ReachLimit& limit, const ReachGoal& goal);

// The same-body case: the real goal is both the fade driver and the blend base.
glm::vec3 limit_goal_to_reach(const ReachLimit& limit, const ReachSphere& sphere,
                              glm::vec3 real_goal_world_m, glm::vec3 distorted_goal_world_m);

}  // namespace egoreach
