#include "egoreach/core/ik/limb_ik.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

#include "minimal_rotation.h"

namespace egoreach {

namespace {

// Below this root->goal distance the axis has no direction of its own.
constexpr float kDegenerateAxisM = 1e-7f;

// The unit component of v perpendicular to unit axis u, or nullopt when it is shorter
// than min_length.
std::optional<glm::vec3> perpendicular_dir(glm::vec3 v, glm::vec3 u, float min_length) {
  const glm::vec3 perp = v - glm::dot(v, u) * u;
  const float length = glm::length(perp);
  if (!(length > min_length)) {
    return std::nullopt;
  }
  return perp / length;
}

}  // namespace

LimbIkSolver::LimbIkSolver(glm::vec3 initial_reference_dir)
    : reference_dir_(initial_reference_dir) {}

void LimbIkSolver::reset(glm::vec3 reference_dir) {
  reference_dir_ = reference_dir;
  has_axis_ = false;
}

void LimbIkSolver::carry_reference_to(glm::vec3 axis_dir) {
  if (has_axis_) {
    reference_dir_ = detail::minimal_rotation(axis_dir_, axis_dir) * reference_dir_;
  }
  // The rotated reference is perpendicular up to rounding; re-projecting keeps it so over
  // thousands of frames. On the first frame this takes the initial direction's
  // perpendicular part, or any perpendicular if it is parallel to the axis.
  const std::optional<glm::vec3> perp = perpendicular_dir(reference_dir_, axis_dir, 1e-6f);
  reference_dir_ = perp ? *perp : detail::any_perpendicular(axis_dir);
  axis_dir_ = axis_dir;
  has_axis_ = true;
}

LimbIkSolution LimbIkSolver::solve(const LimbIkGoal& goal) {
  const float upper_m = goal.upper_length_m;
  const float lower_m = goal.lower_length_m;
  assert(upper_m > 0.0f && lower_m > 0.0f);

  const glm::vec3 axis_m = goal.goal_pos_m - goal.root_pos_m;
  const float goal_distance_m = glm::length(axis_m);
  glm::vec3 axis_dir;
  if (goal_distance_m > kDegenerateAxisM) {
    axis_dir = axis_m / goal_distance_m;
  } else if (has_axis_) {
    axis_dir = axis_dir_;  // goal on the root: keep the last direction
  } else {
    axis_dir = detail::any_perpendicular(glm::normalize(reference_dir_));
  }
  carry_reference_to(axis_dir);

  if (goal.swivel_hint_pos_m) {
    if (const std::optional<glm::vec3> hint_dir = perpendicular_dir(
            *goal.swivel_hint_pos_m - goal.root_pos_m, axis_dir, kHintMinPerpendicularM)) {
      reference_dir_ = *hint_dir;
    }
  }

  const float max_reach_m = upper_m + lower_m;
  const float min_reach_m = std::abs(upper_m - lower_m);
  const float reach_m = std::clamp(goal_distance_m, min_reach_m, max_reach_m);

  LimbIkSolution solution;
  solution.miss_distance_m = std::abs(goal_distance_m - reach_m);
  solution.reached = solution.miss_distance_m <= kReachToleranceM;
  solution.end_pos_m = goal.root_pos_m + reach_m * axis_dir;

  // Law of cosines for the angle at the root between the axis and the upper bone, in
  // double: near full extension sin = sqrt(1 - cos^2) would turn a float rounding of cos
  // into a tenth of a millimetre of elbow. On the clamped shells the angle is exact. At
  // reach 0 (equal bones, goal on the root) its limit, (d / 2 a) -> 0, is a right angle.
  double cos_root = 0.0;
  if (reach_m == max_reach_m) {
    cos_root = 1.0;
  } else if (reach_m <= kDegenerateAxisM) {
    cos_root = 0.0;
  } else if (reach_m == min_reach_m) {
    cos_root = upper_m >= lower_m ? 1.0 : -1.0;
  } else {
    const double a = upper_m;
    const double b = lower_m;
    const double d = reach_m;
    cos_root = std::clamp((a * a + d * d - b * b) / (2.0 * a * d), -1.0, 1.0);
  }
  const float sin_root = static_cast<float>(std::sqrt(1.0 - cos_root * cos_root));
  solution.mid_pos_m = goal.root_pos_m + upper_m * (static_cast<float>(cos_root) * axis_dir +
                                                    sin_root * reference_dir_);
  return solution;
}

}  // namespace egoreach
