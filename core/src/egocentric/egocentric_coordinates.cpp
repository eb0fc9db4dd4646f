#include "egoreach/core/egocentric/egocentric_coordinates.h"

#include <array>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "egoreach/core/body/closest_point.h"

namespace egoreach {
namespace {

using H = HumanoidJoint;

struct SurfaceHit {
  glm::vec3 point_m;
  glm::vec3 normal;  // outward, world
  glm::vec3 param;   // barycentric or (t, 0, 0)
};

SurfaceHit closest_on_element(const BodyModel& body, const BodyState& state, int element,
                              glm::vec3 p) {
  if (body.is_triangle(element)) {
    const auto& idx = body.triangles[element].points;
    const TrianglePoint hit =
        closest_point_on_triangle(p, state.point_pos_world_m[idx[0]],
                                  state.point_pos_world_m[idx[1]], state.point_pos_world_m[idx[2]]);
    return {hit.point_m, state.triangle_frames[element][2], hit.barycentric};
  }
  const int c = element - static_cast<int>(body.triangles.size());
  const glm::vec3 start = state.capsule_start_world_m[c];
  const glm::vec3 end = state.capsule_end_world_m[c];
  const float t = closest_parameter_on_segment(p, start, end);
  const glm::vec3 axis_point = start + t * (end - start);
  const glm::vec3 radial = p - axis_point;
  const float radial_length = glm::length(radial);
  // On the axis itself any radial direction is as near: take the frame's first axis.
  const glm::vec3 normal =
      radial_length > 1e-7f ? radial / radial_length : state.capsule_frames[c][0];
  return {axis_point + body.capsules[c].radius_m * normal, normal, {t, 0.0f, 0.0f}};
}

glm::vec3 to_local(const glm::mat3& frame, glm::vec3 v) {
  return {glm::dot(frame[0], v), glm::dot(frame[1], v), glm::dot(frame[2], v)};
}

// The gap below which the nearest pair between the effector's axis and an element is
// refined by a second projection (contacts and near elements need it exact).
constexpr float kRefineBelowM = 0.15f;

const glm::mat3& element_frame(const BodyModel& body, const BodyState& state, int element) {
  if (body.is_triangle(element))
    return state.triangle_frames[element];
  return state.capsule_frames[element - body.triangles.size()];
}

// The canonical skeleton's tree, for kinematic paths between body parts.
constexpr std::array<int, kHumanoidJointCount> kCanonicalParent = [] {
  std::array<int, kHumanoidJointCount> parent{};
  const auto set = [&](H child, H p) { parent[static_cast<int>(child)] = static_cast<int>(p); };
  parent[static_cast<int>(H::kHips)] = -1;
  set(H::kSpine, H::kHips);
  set(H::kChest, H::kSpine);
  set(H::kNeck, H::kChest);
  set(H::kHead, H::kNeck);
  set(H::kLeftShoulder, H::kChest);
  set(H::kLeftUpperArm, H::kLeftShoulder);
  set(H::kLeftLowerArm, H::kLeftUpperArm);
  set(H::kLeftHand, H::kLeftLowerArm);
  set(H::kRightShoulder, H::kChest);
  set(H::kRightUpperArm, H::kRightShoulder);
  set(H::kRightLowerArm, H::kRightUpperArm);
  set(H::kRightHand, H::kRightLowerArm);
  set(H::kLeftUpperLeg, H::kHips);
  set(H::kLeftLowerLeg, H::kLeftUpperLeg);
  set(H::kLeftFoot, H::kLeftLowerLeg);
  set(H::kRightUpperLeg, H::kHips);
  set(H::kRightLowerLeg, H::kRightUpperLeg);
  set(H::kRightFoot, H::kRightLowerLeg);
  return parent;
}();

H effector_role(Effector effector) {
  switch (effector) {
    case Effector::kLeftHand:
      return H::kLeftHand;
    case Effector::kRightHand:
      return H::kRightHand;
    case Effector::kLeftFoot:
      return H::kLeftFoot;
    case Effector::kRightFoot:
      return H::kRightFoot;
  }
  return H::kRightHand;
}

// Molla's tau: the length of the kinematic path from the surface point x to the effector,
// each bone projected on the direction of v (absolute values, so that bones going back and
// forth both count). Roles the rig lacks are skipped.
float path_length_m(const BodyModel& body, const BodyState& state, H from, H to,
                    glm::vec3 surface_point_m, glm::vec3 direction) {
  std::array<int, kHumanoidJointCount> up_from{}, up_to{};
  int n_from = 0, n_to = 0;
  for (int j = static_cast<int>(from); j >= 0; j = kCanonicalParent[j])
    up_from[n_from++] = j;
  for (int j = static_cast<int>(to); j >= 0; j = kCanonicalParent[j])
    up_to[n_to++] = j;
  // Drop the common ancestors but the lowest.
  while (n_from > 1 && n_to > 1 && up_from[n_from - 2] == up_to[n_to - 2]) {
    --n_from;
    --n_to;
  }
  std::array<int, 2 * kHumanoidJointCount> path{};
  int n = 0;
  for (int i = 0; i < n_from; ++i)
    path[n++] = up_from[i];
  for (int i = n_to - 2; i >= 0; --i)
    path[n++] = up_to[i];

  float tau = 0.0f;
  glm::vec3 previous = surface_point_m;
  for (int i = 0; i < n; ++i) {
    if (body.humanoid.joints[path[i]] == kNoJoint)
      continue;
    const glm::vec3 joint_pos = state.humanoid_pos_world_m[path[i]];
    tau += std::abs(glm::dot(joint_pos - previous, direction));
    previous = joint_pos;
  }
  return tau;
}

}  // namespace

void reserve_coordinates(const BodyModel& body, EgocentricCoordinates& out) {
  out.elements.reserve(body.element_count());
  out.triangle_hits.resize(static_cast<int>(body.triangles.size()));
}

void encode_effector(const BodyModel& body, const BodyState& state, Effector effector,
                     const EgocentricParams& params, EgocentricCoordinates& out) {
  const EffectorShape& shape = body.effector(effector);
  const int e = static_cast<int>(effector);
  const glm::vec3 base = state.effector_base_world_m[e];
  const glm::vec3 axis = state.effector_axis_world_m[e];
  const glm::vec3 goal = base + shape.goal_fraction * axis;

  out.effector = effector;
  out.elements.resize(shape.elements.size());  // within the reserved capacity
  if (static_cast<int>(out.triangle_hits.x.size()) != state.triangle_batch.size()) {
    reserve_coordinates(body, out);  // first use without reserve_coordinates()
  }
  state.triangle_batch.closest_points(goal, out.triangle_hits);
  out.nearest_gap_m = INFINITY;
  out.nearest_element = -1;
  double weight_sum = 0.0;
  for (std::size_t k = 0; k < shape.elements.size(); ++k) {
    const int element = shape.elements[k];
    // The nearest pair between the effector's axis and the element, by alternating
    // projections (both are convex; two rounds are within a millimetre on a body mesh).
    // Far elements keep the first projection: their weight is small, and decoding is
    // exact for any point of the effector's axis, nearest or not.
    SurfaceHit hit;
    if (body.is_triangle(element)) {
      const TriangleBatch::Hits& h = out.triangle_hits;
      hit = {{h.x[element], h.y[element], h.z[element]},
             state.triangle_frames[element][2],
             {1.0f - h.v[element] - h.w[element], h.v[element], h.w[element]}};
    } else {
      hit = closest_on_element(body, state, element, goal);
    }
    float s = closest_parameter_on_segment(hit.point_m, base, base + axis);
    if (glm::distance(hit.point_m, base + s * axis) < kRefineBelowM) {
      hit = closest_on_element(body, state, element, base + s * axis);
      s = closest_parameter_on_segment(hit.point_m, base, base + axis);
    }
    const glm::vec3 effector_point = base + s * axis;

    const glm::vec3 to_effector = effector_point - hit.point_m;
    const float distance = glm::length(to_effector);
    const glm::vec3 direction = distance > 1e-7f ? to_effector / distance : hit.normal;
    const float gap = distance - shape.radius_m;

    const float clamped_gap = std::max(std::abs(gap), params.proximity_epsilon_m);
    // k = 2 (the default) and k = 1 without pow(), which dominates the encoding otherwise.
    const float proximity = params.proximity_exponent == 2.0f ? 1.0f / (clamped_gap * clamped_gap)
                            : params.proximity_exponent == 1.0f
                                ? 1.0f / clamped_gap
                                : 1.0f / std::pow(clamped_gap, params.proximity_exponent);
    const float orthogonality =
        std::max(glm::dot(hit.normal, direction), params.orthogonality_epsilon);

    ElementCoordinate& c = out.elements[k];
    c.element = element;
    if (params.local_parameters) {
      const glm::mat3& frame = element_frame(body, state, element);
      c.surface_param = hit.param;
      // Into the element's frame: the transpose of an orthonormal frame, as three dots.
      c.normal_local =
          body.is_triangle(element) ? glm::vec3(0.0f, 0.0f, 1.0f) : to_local(frame, hit.normal);
      c.direction_local = to_local(frame, direction);
    }
    c.direction_world = direction;
    c.gap_m = gap;
    c.effector_param = s;
    c.weight = proximity * orthogonality;
    c.path_length_m = params.normalise_by_path
                          ? path_length_m(body, state, body.element_role(element),
                                          effector_role(effector), hit.point_m, direction)
                          : 1.0f;
    weight_sum += c.weight;
    if (gap < out.nearest_gap_m) {
      out.nearest_gap_m = gap;
      out.nearest_element = element;
    }
  }
  const float inverse_sum = weight_sum > 0.0 ? static_cast<float>(1.0 / weight_sum) : 0.0f;
  for (ElementCoordinate& c : out.elements)
    c.weight *= inverse_sum;
}

glm::vec3 decode_effector(const BodyModel& body, const BodyState& state,
                          const EgocentricCoordinates& coordinates, const Distortion& distortion,
                          const EgocentricParams& params) {
  assert(params.local_parameters);  // decoding rebuilds every element from them
  const EffectorShape& shape = body.effector(coordinates.effector);
  const int e = static_cast<int>(coordinates.effector);
  const glm::vec3 axis = state.effector_axis_world_m[e];
  // Accumulate in double: the sum of ~50 weighted points must come back to 1e-6 m.
  // Dividing by the sum of the float weights removes their normalisation's rounding.
  glm::dvec3 goal(0.0);
  double weight_sum = 0.0;
  const bool linear = distortion.kind == DistortionKind::kLinearGain;
  const float linear_factor = linear ? static_cast<float>(gain_factor(distortion.gain_db)) : 1.0f;
  for (const ElementCoordinate& c : coordinates.elements) {
    const int element = c.element;
    glm::vec3 surface_point;
    if (body.is_triangle(element)) {
      const auto& idx = body.triangles[element].points;
      surface_point = c.surface_param.x * state.point_pos_world_m[idx[0]] +
                      c.surface_param.y * state.point_pos_world_m[idx[1]] +
                      c.surface_param.z * state.point_pos_world_m[idx[2]];
    } else {
      const int k = element - static_cast<int>(body.triangles.size());
      const glm::vec3 start = state.capsule_start_world_m[k];
      const glm::vec3 axis_point =
          start + c.surface_param.x * (state.capsule_end_world_m[k] - start);
      surface_point =
          axis_point + body.capsules[k].radius_m * (state.capsule_frames[k] * c.normal_local);
    }
    const glm::vec3 direction = element_frame(body, state, element) * c.direction_local;
    // A touch or a penetration is never distorted (D(0) = 0; no gain pushes into the body).
    float gap = c.gap_m;
    if (gap > 0.0f)
      gap = linear ? linear_factor * gap : distortion.distorted_distance_m(gap);
    if (params.normalise_by_path && c.path_length_m > 1e-6f) {
      // Rescale from the encoding body's proportions to this body's own (Molla's tau).
      gap *= path_length_m(body, state, body.element_role(element),
                           effector_role(coordinates.effector), surface_point, direction) /
             c.path_length_m;
    }
    const glm::vec3 point = surface_point + direction * (shape.radius_m + gap) +
                            (shape.goal_fraction - c.effector_param) * axis;
    goal += static_cast<double>(c.weight) * glm::dvec3(point);
    weight_sum += c.weight;
  }
  return weight_sum > 0.0 ? glm::vec3(goal / weight_sum)
                          : state.effector_goal_world_m(body, coordinates.effector);
}

glm::vec3 goal_displacement_in_encoding_pose(const EgocentricCoordinates& coordinates,
                                             const Distortion& distortion) {
  if (distortion.is_identity())
    return glm::vec3(0.0f);
  const bool linear = distortion.kind == DistortionKind::kLinearGain;
  const float linear_factor = linear ? static_cast<float>(gain_factor(distortion.gain_db)) : 1.0f;
  glm::dvec3 displacement(0.0);
  double weight_sum = 0.0;
  for (const ElementCoordinate& c : coordinates.elements) {
    weight_sum += c.weight;
    if (c.gap_m <= 0.0f)
      continue;  // a touch or a penetration is never distorted
    const float distorted =
        linear ? linear_factor * c.gap_m : distortion.distorted_distance_m(c.gap_m);
    displacement +=
        static_cast<double>(c.weight * (distorted - c.gap_m)) * glm::dvec3(c.direction_world);
  }
  return weight_sum > 0.0 ? glm::vec3(displacement / weight_sum) : glm::vec3(0.0f);
}

}  // namespace egoreach
