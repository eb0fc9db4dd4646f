#include "egoreach/core/tracking/elbow_swivel.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

#include "ik/minimal_rotation.h"

namespace egoreach::tracking {
namespace {

constexpr int kGridSteps = 72;  // 5 degrees
constexpr int kRefineSteps = 24;
constexpr float kTwoPi = 6.2831853f;
constexpr float kGoldenRatio = 0.618034f;

// The circle of elbow positions: centre, radius, an orthonormal basis of its plane, and the
// wrist as the bones can reach it.
struct Circle {
  glm::vec3 axis{0.0f};
  glm::vec3 centre_m{0.0f};
  float radius_m = 0.0f;
  glm::vec3 basis_a{0.0f};
  glm::vec3 basis_b{0.0f};
  glm::vec3 wrist_m{0.0f};
};

Circle elbow_circle(const SwivelInput& in) {
  assert(in.upper_m > 0.0f && in.lower_m > 0.0f);
  Circle circle;
  const glm::vec3 span = in.wrist_m - in.shoulder_m;
  const float distance = glm::length(span);
  circle.axis = distance > 1e-7f ? span / distance : -in.down;
  const float max_reach = in.upper_m + in.lower_m;
  const float min_reach = std::abs(in.upper_m - in.lower_m);
  const float reach = std::clamp(distance, min_reach, max_reach);
  const double a = in.upper_m;
  const double b = in.lower_m;
  const double d = reach;
  // On the clamped shells the angle is exact (as in LimbIkSolver).
  double cos_root = 0.0;
  if (reach == max_reach) {
    cos_root = 1.0;
  } else if (reach == min_reach) {
    cos_root = a >= b ? 1.0 : -1.0;
  } else if (d > 1e-7) {
    cos_root = std::clamp((a * a + d * d - b * b) / (2.0 * a * d), -1.0, 1.0);
  }
  circle.centre_m = in.shoulder_m + static_cast<float>(a * cos_root) * circle.axis;
  circle.radius_m = static_cast<float>(a * std::sqrt(1.0 - cos_root * cos_root));
  circle.wrist_m = in.shoulder_m + reach * circle.axis;
  const glm::vec3 down_perp = in.down - glm::dot(in.down, circle.axis) * circle.axis;
  circle.basis_a = glm::length(down_perp) > 1e-3f
                       ? glm::normalize(down_perp)
                       : egoreach::detail::any_perpendicular(circle.axis);
  circle.basis_b = glm::cross(circle.axis, circle.basis_a);
  return circle;
}

// The parameters' scales, computed once per choice rather than per direction.
struct Scales {
  float deviation, flexion, bend, medial_limit, up_limit, up_span;
  explicit Scales(const SwivelParams& p)
      : deviation(1.0f / std::sin(p.sigma_deviation_rad)),
        flexion(1.0f / std::sin(p.sigma_flexion_rad)),
        bend(1.0f / (1.0f - std::cos(p.sigma_bend_rad))),
        medial_limit(std::sin(p.medial_limit_rad)),
        up_limit(std::sin(p.up_limit_rad)),
        up_span(1.0f / (1.0f - up_limit)) {}
};

float cost_on(const SwivelInput& in, const SwivelParams& p, const Scales& k, const Circle& circle,
              glm::vec3 direction) {
  const glm::vec3 elbow_m = circle.centre_m + circle.radius_m * direction;
  const glm::vec3 forearm = circle.wrist_m - elbow_m;
  const float forearm_length = glm::length(forearm);
  const glm::vec3 along = forearm_length > 0.0f ? forearm / forearm_length : circle.axis;
  const float deviation = glm::dot(along, in.hand_radial) * k.deviation;
  const float flexion = glm::dot(along, in.hand_palmar) * k.flexion;
  const float bend = (1.0f - glm::dot(along, in.hand_distal)) * k.bend;
  float cost = deviation * deviation + flexion * flexion + bend * bend;

  const float medial = std::max(0.0f, glm::dot(direction, in.medial) - k.medial_limit);
  cost += p.medial_weight * medial * medial;
  const float up = std::max(0.0f, -glm::dot(direction, in.down) - k.up_limit) * k.up_span;
  cost += p.up_weight * up * up;
  cost += p.gravity_weight * (1.0f - glm::dot(direction, in.down));
  if (glm::dot(in.previous_direction, in.previous_direction) > 0.5f)
    cost += p.continuity_weight * (1.0f - glm::dot(direction, in.previous_direction));
  return cost;
}

glm::vec3 direction_at(const Circle& circle, float angle_rad) {
  return std::cos(angle_rad) * circle.basis_a + std::sin(angle_rad) * circle.basis_b;
}

}  // namespace

float elbow_swivel_cost(const SwivelInput& input, const SwivelParams& params, glm::vec3 direction) {
  return cost_on(input, params, Scales(params), elbow_circle(input), direction);
}

SwivelChoice choose_elbow_swivel(const SwivelInput& input, const SwivelParams& params) {
  const Circle circle = elbow_circle(input);
  const Scales scales(params);
  const auto cost_at = [&](float angle) {
    return cost_on(input, params, scales, circle, direction_at(circle, angle));
  };
  constexpr float kStep = kTwoPi / kGridSteps;
  float best_angle = 0.0f;
  float best_cost = cost_at(0.0f);
  for (int i = 1; i < kGridSteps; ++i) {
    const float angle = static_cast<float>(i) * kStep;
    const float cost = cost_at(angle);
    if (cost < best_cost) {
      best_cost = cost;
      best_angle = angle;
    }
  }
  // Golden-section search on the two cells around the best grid point.
  float low = best_angle - kStep;
  float high = best_angle + kStep;
  float x1 = high - kGoldenRatio * (high - low);
  float x2 = low + kGoldenRatio * (high - low);
  float f1 = cost_at(x1);
  float f2 = cost_at(x2);
  for (int i = 0; i < kRefineSteps; ++i) {
    if (f1 < f2) {
      high = x2;
      x2 = x1;
      f2 = f1;
      x1 = high - kGoldenRatio * (high - low);
      f1 = cost_at(x1);
    } else {
      low = x1;
      x1 = x2;
      f1 = f2;
      x2 = low + kGoldenRatio * (high - low);
      f2 = cost_at(x2);
    }
  }
  const float refined = 0.5f * (low + high);
  const float refined_cost = cost_at(refined);
  const float angle = refined_cost <= best_cost ? refined : best_angle;

  SwivelChoice choice;
  choice.direction = direction_at(circle, angle);
  choice.elbow_m = circle.centre_m + circle.radius_m * choice.direction;
  choice.cost = std::min(refined_cost, best_cost);
  return choice;
}

}  // namespace egoreach::tracking
