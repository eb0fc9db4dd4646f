#include "egoreach/core/tracking/grip_offset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "body_axes.h"

namespace egoreach::tracking {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* side_name(int side) {
  return side == kLeft ? "left" : "right";
}

std::string degrees(double rad) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f degrees", rad * 180.0 / kPi);
  return text;
}

std::string centimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f cm", m * 100.0);
  return text;
}

Error posture_error(const char* posture, int side, const std::string& what) {
  return make_error(std::string("calibration, ") + posture + ": the " + side_name(side) + " hand " +
                    what);
}

// Eigenvalues of a symmetric 3x3 matrix, largest first (the trigonometric closed form).
glm::dvec3 symmetric_eigenvalues(const glm::dmat3& a) {
  const double p1 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  if (p1 <= 1e-30) {
    double e[3] = {a[0][0], a[1][1], a[2][2]};
    std::sort(e, e + 3, [](double x, double y) { return x > y; });
    return {e[0], e[1], e[2]};
  }
  const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) +
                    (a[2][2] - q) * (a[2][2] - q) + 2.0 * p1;
  const double p = std::sqrt(p2 / 6.0);
  const glm::dmat3 b = (a - q * glm::dmat3(1.0)) * (1.0 / p);
  const double r = std::clamp(glm::determinant(b) / 2.0, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double largest = q + 2.0 * p * std::cos(phi);
  const double smallest = q + 2.0 * p * std::cos(phi + 2.0 * kPi / 3.0);
  return {largest, 3.0 * q - largest - smallest, smallest};
}

// The unit eigenvector of a symmetric matrix for its eigenvalue `lambda` (a simple one): the
// longest cross product of two rows of a - lambda I.
glm::dvec3 eigenvector(const glm::dmat3& a, double lambda) {
  const glm::dmat3 m = a - lambda * glm::dmat3(1.0);
  const glm::dvec3 r0(m[0][0], m[1][0], m[2][0]);
  const glm::dvec3 r1(m[0][1], m[1][1], m[2][1]);
  const glm::dvec3 r2(m[0][2], m[1][2], m[2][2]);
  glm::dvec3 best = glm::cross(r0, r1);
  for (const glm::dvec3 c : {glm::cross(r0, r2), glm::cross(r1, r2)}) {
    if (glm::dot(c, c) > glm::dot(best, best))
      best = c;
  }
  return glm::normalize(best);
}

// The samples of a fixed point's problem: (R_i - R_mean) x = p_mean - p_i.
struct PivotSystem {
  std::vector<glm::dmat3> a;  // R_i - R_mean
  std::vector<glm::dvec3> b;  // p_i - p_mean
  std::vector<glm::dquat> rotation;
  glm::dquat mean_rotation{1.0, 0.0, 0.0, 0.0};
  glm::dmat3 normal{0.0};  // sum a_i^T a_i
  glm::dvec3 moment{0.0};  // sum a_i^T b_i

  static PivotSystem of(std::span<const DevicePose> samples) {
    PivotSystem s;
    glm::dvec3 mean_p(0.0);
    glm::dmat3 mean_r(0.0);
    glm::dquat sum(0.0, 0.0, 0.0, 0.0);
    for (const DevicePose& pose : samples) {
      if (!pose.valid)
        continue;
      glm::dquat q(pose.orientation);
      // q and -q are one rotation: add each on the first one's side.
      if (!s.rotation.empty() && glm::dot(s.rotation.front(), q) < 0.0)
        q = -q;
      s.rotation.push_back(q);
      s.b.emplace_back(pose.position_m);
      mean_p += glm::dvec3(pose.position_m);
      mean_r += glm::mat3_cast(q);
      sum += q;
    }
    const double n = static_cast<double>(s.b.size());
    if (s.b.empty())
      return s;
    mean_p /= n;
    mean_r *= 1.0 / n;
    s.mean_rotation = glm::normalize(sum);
    for (std::size_t i = 0; i < s.b.size(); ++i) {
      s.a.push_back(glm::mat3_cast(s.rotation[i]) - mean_r);
      s.b[i] -= mean_p;
      s.normal += glm::transpose(s.a[i]) * s.a[i];
      s.moment += glm::transpose(s.a[i]) * s.b[i];
    }
    return s;
  }
  int count() const { return static_cast<int>(b.size()); }
  double rms_residual(glm::dvec3 x) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const glm::dvec3 r = a[i] * x + b[i];
      sum += glm::dot(r, r);
    }
    return std::sqrt(sum / static_cast<double>(b.size()));
  }
};

constexpr int kMinSamples = 10;

}  // namespace

GripOffset nominal_grip_offset(const HeadsetGeometry& geometry, int side) {
  const float palm = side == kLeft ? 1.0f : -1.0f;
  return {wrist_in_grip_m(geometry, side),
          {0.0f, -1.0f, 0.0f},
          {0.0f, 0.0f, -1.0f},
          {palm, 0.0f, 0.0f}};
}

Result<GripOffset> measure_grip_offset(std::span<const DevicePose> wrist_turn,
                                       std::span<const DevicePose> elbow_bend, int side) {
  // The wrist: the grip's fixed point while the hand turns about it.
  const PivotSystem turn = PivotSystem::of(wrist_turn);
  if (turn.count() < kMinSamples) {
    return posture_error("turn the wrists", side,
                         "was tracked in " + std::to_string(turn.count()) + " samples, not " +
                             std::to_string(kMinSamples) + ": keep the controller in view");
  }
  const double n_turn = static_cast<double>(turn.count());
  const glm::dvec3 turn_eigen = symmetric_eigenvalues(turn.normal * (1.0 / n_turn));
  const double least_turn_rad = std::sqrt(std::max(0.0, turn_eigen.z));
  if (least_turn_rad < kMinWristTurnRad) {
    return posture_error("turn the wrists", side,
                         "turned " + degrees(least_turn_rad) +
                             " about its least-turned axis, not " + degrees(kMinWristTurnRad) +
                             ": bend the wrist forward and back and side to side, or turn "
                             "the palm up and down");
  }
  const glm::dvec3 wrist = -(glm::inverse(turn.normal) * turn.moment);
  if (const double residual = turn.rms_residual(wrist); residual > kMaxPivotResidualM) {
    return posture_error("turn the wrists", side,
                         "turned about no fixed wrist (off by " + centimetres(residual) +
                             "): keep the forearm still while the wrist moves");
  }
  if (glm::length(wrist) > kMaxWristFromGripM) {
    return posture_error("turn the wrists", side,
                         "turned about a point " + centimetres(glm::length(wrist)) +
                             " from the controller, not a wrist: hold the controller in the hand");
  }

  // The elbow's flexion axis: the principal axis of the rotations from their mean (world).
  const PivotSystem bend = PivotSystem::of(elbow_bend);
  if (bend.count() < kMinSamples) {
    return posture_error("bend the elbows", side,
                         "was tracked in " + std::to_string(bend.count()) + " samples, not " +
                             std::to_string(kMinSamples) + ": keep the controller in view");
  }
  glm::dmat3 spread(0.0);
  std::vector<glm::dvec3> turned;
  for (const glm::dquat& q : bend.rotation) {
    glm::dquat rel = q * glm::conjugate(bend.mean_rotation);
    if (rel.w < 0.0)
      rel = -rel;
    const glm::dvec3 v(rel.x, rel.y, rel.z);
    const double s = glm::length(v);
    const glm::dvec3 rotation_vector =
        s > 1e-12 ? (2.0 * std::atan2(s, rel.w) / s) * v : glm::dvec3(0.0);
    turned.push_back(rotation_vector);
    spread += glm::outerProduct(rotation_vector, rotation_vector);
  }
  const glm::dvec3 spread_eigen = symmetric_eigenvalues(spread);
  const bool turned_at_all = spread_eigen.x > 1e-12;
  const glm::dvec3 axis_world =
      turned_at_all ? eigenvector(spread, spread_eigen.x) : glm::dvec3(1.0, 0.0, 0.0);
  double lo = 0.0, hi = 0.0;
  for (const glm::dvec3& v : turned) {
    lo = std::min(lo, glm::dot(v, axis_world));
    hi = std::max(hi, glm::dot(v, axis_world));
  }
  if (hi - lo < kMinElbowBendRad) {
    return posture_error("bend the elbows", side,
                         "bent the elbow " + degrees(hi - lo) + ", not " +
                             degrees(kMinElbowBendRad) +
                             ": bend it, the hand up towards the shoulder, and straighten it");
  }
  glm::dvec3 axis(0.0);
  for (const glm::dquat& q : bend.rotation)
    axis += glm::conjugate(q) * axis_world;
  axis = glm::normalize(axis);
  // A point of the axis: the fixed point in the plane across it (the system is singular
  // along the axis).
  const glm::dvec3 helper =
      std::abs(axis.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 e1 = glm::normalize(glm::cross(axis, helper));
  const glm::dvec3 e2 = glm::cross(axis, e1);
  const double m11 = glm::dot(e1, bend.normal * e1), m12 = glm::dot(e1, bend.normal * e2);
  const double m22 = glm::dot(e2, bend.normal * e2);
  const double g1 = glm::dot(e1, bend.moment), g2 = glm::dot(e2, bend.moment);
  const double det = m11 * m22 - m12 * m12;
  const glm::dvec3 on_axis =
      -((m22 * g1 - m12 * g2) / det) * e1 - ((m11 * g2 - m12 * g1) / det) * e2;
  if (const double residual = bend.rms_residual(on_axis); residual > kMaxPivotResidualM) {
    return posture_error("bend the elbows", side,
                         "bent about no fixed elbow (off by " + centimetres(residual) +
                             "): keep the upper arm still at the side");
  }
  const glm::dvec3 elbow = on_axis + glm::dot(wrist - on_axis, axis) * axis;
  const double forearm_m = glm::distance(wrist, elbow);
  if (!(forearm_m >= 0.12 && forearm_m <= 0.5)) {
    return posture_error("bend the elbows", side,
                         "has its wrist " + centimetres(forearm_m) +
                             " from the elbow's axis, not 12 to 50 cm: bend the elbow, not "
                             "the wrist or the shoulder");
  }
  const glm::dvec3 distal = glm::normalize(wrist - elbow);
  const GripOffset nominal = nominal_grip_offset({}, side);
  glm::dvec3 palmar = glm::normalize(axis - glm::dot(axis, distal) * distal);
  if (glm::dot(palmar, glm::dvec3(nominal.palmar)) < 0.0)
    palmar = -palmar;
  // Mirror images (body_axes.h): the left palm faces distal x radial, the right one
  // radial x distal.
  const glm::dvec3 radial = side == kLeft ? glm::cross(palmar, distal) : glm::cross(distal, palmar);
  return GripOffset{glm::vec3(wrist), glm::vec3(distal), glm::vec3(radial), glm::vec3(palmar)};
}

std::vector<DevicePose> grip_samples(std::span<const TrackedDevices> samples, int side) {
  std::vector<DevicePose> grips;
  grips.reserve(samples.size());
  for (const TrackedDevices& sample : samples)
    grips.push_back(sample.grip[side]);
  return grips;
}

Status mount_grips(const Skeleton& skeleton, const Pose& reference_pose,
                   const std::array<GripOffset, kHandCount>& offsets, HeadsetModel& model) {
  auto humanoid = map_humanoid(skeleton);
  if (!humanoid)
    return Error{humanoid.error()};
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, reference_pose, global);
  const std::optional<detail::BodyAxes> body = detail::body_axes(humanoid.value(), global);
  if (!body)
    return make_error("the reference pose gives no body directions");
  for (const int side : {kLeft, kRight}) {
    const std::optional<detail::HandAxes> hand =
        detail::hand_axes(humanoid.value(), global, *body, side);
    if (!hand) {
      return make_error(std::string("the reference pose's ") + side_name(side) +
                        " forearm has no length or points forward");
    }
    const GripOffset& o = offsets[side];
    // The grip's rotation takes the offset's axes to the hand's: R = H O^T.
    const glm::mat3 h(hand->distal, hand->radial, hand->palmar);
    const glm::mat3 o_axes(o.distal, o.radial, o.palmar);
    const glm::quat grip_rotation = glm::normalize(glm::quat_cast(h * glm::transpose(o_axes)));
    const JointIndex wrist =
        humanoid.value()[side == kLeft ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand];
    const RigidTransform& g = global[wrist];
    const glm::vec3 grip_m = g.translation_m - grip_rotation * o.wrist_in_grip_m;
    DeviceMount& mount = model.grip[side];
    mount.joint = wrist;
    mount.in_joint.rotation = glm::normalize(glm::conjugate(g.rotation) * grip_rotation);
    mount.in_joint.translation_m = g.apply_inverse(grip_m);
  }
  return {};
}

RigidTransform grip_hold_transform(const GripHold& hold) {
  RigidTransform t;
  t.translation_m = {0.0f, -hold.depth_m, -hold.lateral_m};
  t.rotation = glm::normalize(glm::angleAxis(hold.yaw_rad, glm::vec3(0.0f, 1.0f, 0.0f)) *
                              glm::angleAxis(hold.pitch_rad, glm::vec3(1.0f, 0.0f, 0.0f)) *
                              glm::angleAxis(hold.roll_rad, glm::vec3(0.0f, 0.0f, 1.0f)));
  return t;
}

GripOffset held_grip_offset(const GripOffset& nominal, const GripHold& hold) {
  const RigidTransform held = grip_hold_transform(hold);
  const glm::quat back = glm::conjugate(held.rotation);
  return {held.apply_inverse(nominal.wrist_in_grip_m), back * nominal.distal, back * nominal.radial,
          back * nominal.palmar};
}

void hold_grips(const GripHold& hold, HeadsetModel& model) {
  const RigidTransform held = grip_hold_transform(hold);
  for (DeviceMount& grip : model.grip) {
    grip.in_joint.translation_m = grip.in_joint.apply(held.translation_m);
    grip.in_joint.rotation = glm::normalize(grip.in_joint.rotation * held.rotation);
  }
}

Result<GripHold> parse_grip_hold(std::string_view text) {
  static constexpr const char* kFields[] = {"depth_m", "lateral_m", "roll_deg", "pitch_deg",
                                            "yaw_deg"};
  float values[5] = {};
  std::size_t at = 0;
  for (int i = 0; i < 5; ++i) {
    const std::size_t end = i < 4 ? text.find(',', at) : text.size();
    if (end == std::string_view::npos) {
      return make_error("the grip hold '" + std::string(text) +
                        "' has fewer than five fields: depth_m,lateral_m,roll_deg,pitch_deg,"
                        "yaw_deg");
    }
    const std::string_view field = text.substr(at, end - at);
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), values[i]);
    if (ec != std::errc() || ptr != field.data() + field.size() || !std::isfinite(values[i]))
      return make_error("the grip hold's " + std::string(kFields[i]) + " '" + std::string(field) +
                        "' is not a number");
    const float limit = i < 2 ? 0.05f : 45.0f;
    if (std::abs(values[i]) > limit) {
      return make_error("the grip hold's " + std::string(kFields[i]) + " " + std::string(field) +
                        " is outside +-" + (i < 2 ? "0.05 m" : "45 degrees"));
    }
    at = end + 1;
  }
  const float to_rad = static_cast<float>(kPi / 180.0);
  return GripHold{values[0], values[1], values[2] * to_rad, values[3] * to_rad, values[4] * to_rad};
}

}  // namespace egoreach::tracking
