#pragma once
// Analytic two-bone IK for a limb (shoulder-elbow-wrist, hip-knee-ankle), SPEC section 3.
// The end joint goes to the goal (or as close as the bone lengths allow); the mid joint
// (elbow, knee) lies on the circle around the root->goal axis, at the swivel direction:
// - the hint's component perpendicular to the axis, when the hint is given and that
//   component is longer than kHintMinPerpendicularM (a tracked or source elbow/knee);
// - otherwise a reference direction carried from the previous frame's axis to the current
//   one by the minimal rotation between them (parallel transport, Molla & Boulic 2013). A
//   fixed reference such as "up" is undefined when the axis points along it and the elbow
//   flips there; the carried one is defined for every axis, so the swivel has no
//   singularity inside the reach space. Each used hint becomes the new reference, so a
//   hint that drops out leaves the elbow where it was.
// Parallel transport is path-dependent: after a closed loop of the goal without hints the
// swivel comes back rotated by the solid angle the axis enclosed. Pass a hint (the source
// pose's elbow, or a posture rule) to anchor it.
// Units: metres; frame: world, for every point in and out.

#include <optional>

#include <glm/vec3.hpp>

namespace egoreach {

struct LimbIkGoal {
  glm::vec3 root_pos_m{0.0f};                  // shoulder / hip, world
  float upper_length_m = 0.0f;                 // root -> mid, > 0
  float lower_length_m = 0.0f;                 // mid -> end, > 0
  glm::vec3 goal_pos_m{0.0f};                  // wrist / ankle goal, world
  std::optional<glm::vec3> swivel_hint_pos_m;  // tracked or source elbow / knee, world
};

struct LimbIkSolution {
  glm::vec3 mid_pos_m{0.0f};  // elbow / knee, world
  glm::vec3 end_pos_m{0.0f};  // wrist / ankle, world
  // False when the goal is farther than upper + lower or closer than |upper - lower| (by
  // more than kReachToleranceM): the limb is then straight (or folded) towards the goal.
  bool reached = false;
  float miss_distance_m = 0.0f;  // |end - goal| (<= kReachToleranceM when reached)
};

class LimbIkSolver {
 public:
  // A hint closer to the axis than this gives no usable direction (float rounding of
  // metre-scale positions is ~1e-7 m, so 20 um still gives the direction to ~0.3 degree).
  static constexpr float kHintMinPerpendicularM = 2e-5f;
  // A goal this close outside the reachable shell still counts as reached.
  static constexpr float kReachToleranceM = 1e-6f;

  // initial_reference_dir: the swivel direction for the first frame (world; need not be
  // unit or perpendicular to the axis: its perpendicular component is used). The default
  // points the elbow along -Z; pass the rig's natural mid-joint direction (elbow back and
  // down, knee forward).
  explicit LimbIkSolver(glm::vec3 initial_reference_dir = {0.0f, 0.0f, -1.0f});

  // Allocation-free.
  LimbIkSolution solve(const LimbIkGoal& goal);
  // Forgets the carried frame; the next solve starts from reference_dir.
  void reset(glm::vec3 reference_dir);

  // The current swivel reference: unit, perpendicular to the last solved axis.
  glm::vec3 reference_dir() const { return reference_dir_; }

 private:
  // Moves the carried reference onto the plane perpendicular to axis_dir.
  void carry_reference_to(glm::vec3 axis_dir);

  glm::vec3 reference_dir_;
  glm::vec3 axis_dir_{0.0f, -1.0f, 0.0f};
  bool has_axis_ = false;
};

}  // namespace egoreach
