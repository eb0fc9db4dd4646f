#include "egoreach/core/motion/euler_angles.h"

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>

namespace egoreach {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Below this cos(middle angle) the first and last axes coincide (gimbal lock): only their
// combination is determined, and float input noise would pick the split at random.
constexpr double kGimbalCos = 1e-7;

glm::dquat axis_quat(int axis, double angle_rad) {
  glm::dquat q(std::cos(0.5 * angle_rad), 0.0, 0.0, 0.0);
  q[axis] = std::sin(0.5 * angle_rad);  // glm stores x, y, z, w: q[axis] is the axis part
  return q;
}

// The angle (radians) of the part of `q` that turns about `axis`: exact when q is a
// rotation about that axis, its twist otherwise.
double twist_angle(const glm::dquat& q, int axis) {
  return 2.0 * std::atan2(q[axis], q.w);
}

// `angle_deg` plus the multiple of 360 that brings it nearest to `reference_deg`.
double wrap_near(double angle_deg, double reference_deg) {
  return angle_deg + 360.0 * std::round((reference_deg - angle_deg) / 360.0);
}

struct Angles {
  std::array<double, 3> deg;
};

// The middle angle b (radians, in [-90, 90] degrees) of R = R_i(a) R_j(b) R_k(c), for
// distinct axes i, j, k, and cos(b) >= 0. Row i of R does not depend on a:
// (cb cc, -s cb sc, s sb) on columns (i, j, k), s = +1 for XYZ, YZX, ZXY and -1 otherwise.
struct Middle {
  double b;
  double cos_b;
};
Middle middle_angle(const glm::dmat3& m, int i, int j, int k, double s) {
  auto el = [&m](int row, int col) { return m[col][row]; };  // glm is column-major
  const double cos_b = std::hypot(el(i, i), el(i, j));
  return {std::atan2(s * el(i, k), cos_b), cos_b};
}

double sign_of_order(int i, int j) {
  return j == (i + 1) % 3 ? 1.0 : -1.0;
}

// R = R_i(a) R_j(b) R_k(c): both equivalent solutions, (a, b, c) and
// (a + 180, 180 - b, c + 180), in degrees, not yet wrapped. At gimbal lock the first
// angle is `gimbal_first_deg` and the last one takes the rest.
std::array<Angles, 2> decompose_three_axes(const glm::dquat& q, int i, int j, int k,
                                           double gimbal_first_deg) {
  const glm::dmat3 m = glm::mat3_cast(q);
  const double s = sign_of_order(i, j);
  const Middle middle = middle_angle(m, i, j, k, s);
  // Column k of R does not depend on c: (s sb, -s sa cb, ca cb) on rows (i, j, k).
  const double a =
      middle.cos_b > kGimbalCos ? std::atan2(-s * m[k][j], m[k][k]) : gimbal_first_deg / kDegPerRad;
  const glm::dquat rest = glm::conjugate(axis_quat(i, a) * axis_quat(j, middle.b)) * q;
  const double c = twist_angle(rest, k);
  const Angles first{{a * kDegPerRad, middle.b * kDegPerRad, c * kDegPerRad}};
  const Angles second{{first.deg[0] + 180.0, 180.0 - first.deg[1], first.deg[2] + 180.0}};
  return {first, second};
}

// R ~ R_i(a) R_j(b): b as in the three-axis case (or 180 - b, whichever rebuilds R
// better), then a = the twist about i of R R_j(b)^-1. Exact when R is representable.
std::array<double, 2> decompose_two_axes(const glm::dquat& q, int i, int j) {
  const int k = 3 - i - j;
  const Middle middle = middle_angle(glm::mat3_cast(q), i, j, k, sign_of_order(i, j));
  const std::array<double, 2> candidates = {middle.b, std::numbers::pi - middle.b};
  std::array<double, 2> best{};
  double best_error = 0.0;
  for (std::size_t n = 0; n < candidates.size(); ++n) {
    const double b = candidates[n];
    const double a = twist_angle(q * glm::conjugate(axis_quat(j, b)), i);
    const double error = 1.0 - std::abs(glm::dot(axis_quat(i, a) * axis_quat(j, b), q));
    if (n == 0 || error < best_error) {
      best_error = error;
      best = {a * kDegPerRad, b * kDegPerRad};
    }
  }
  return best;
}

}  // namespace

glm::dquat dquat_from_bvh_euler(std::span<const BvhChannel> rotation_channels,
                                std::span<const double> degrees) {
  assert(rotation_channels.size() == degrees.size());
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  for (std::size_t n = 0; n < rotation_channels.size(); ++n) {
    assert(is_rotation_channel(rotation_channels[n]));
    q = q * axis_quat(channel_axis(rotation_channels[n]), degrees[n] / kDegPerRad);
  }
  return q;
}

glm::quat quat_from_bvh_euler(std::span<const BvhChannel> rotation_channels,
                              std::span<const double> degrees) {
  return glm::quat(dquat_from_bvh_euler(rotation_channels, degrees));
}

void bvh_euler_from_quat(std::span<const BvhChannel> rotation_channels, glm::dquat rotation,
                         std::span<const double> previous_degrees, std::span<double> degrees) {
  const std::size_t n = rotation_channels.size();
  assert(n <= 3 && previous_degrees.size() == n && degrees.size() == n);
  if (n == 0)
    return;
  rotation = glm::normalize(rotation);
  const int i = channel_axis(rotation_channels[0]);
  if (n == 1) {
    degrees[0] = wrap_near(twist_angle(rotation, i) * kDegPerRad, previous_degrees[0]);
    return;
  }
  const int j = channel_axis(rotation_channels[1]);
  assert(i != j);
  if (n == 2) {
    const std::array<double, 2> angles = decompose_two_axes(rotation, i, j);
    for (std::size_t axis = 0; axis < 2; ++axis) {
      degrees[axis] = wrap_near(angles[axis], previous_degrees[axis]);
    }
    return;
  }
  const int k = channel_axis(rotation_channels[2]);
  assert(k == 3 - i - j);
  const std::array<Angles, 2> solutions =
      decompose_three_axes(rotation, i, j, k, previous_degrees[0]);
  double best_cost = 0.0;
  for (std::size_t s = 0; s < solutions.size(); ++s) {
    std::array<double, 3> wrapped{};
    double cost = 0.0;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      wrapped[axis] = wrap_near(solutions[s].deg[axis], previous_degrees[axis]);
      cost += std::abs(wrapped[axis] - previous_degrees[axis]);
    }
    if (s == 0 || cost < best_cost) {
      best_cost = cost;
      for (std::size_t axis = 0; axis < 3; ++axis)
        degrees[axis] = wrapped[axis];
    }
  }
}

}  // namespace egoreach
