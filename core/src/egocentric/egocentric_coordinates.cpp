#include "egoreach/core/egocentric/egocentric_coordinates.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include "simd/vector_clones.h"

namespace egoreach {
namespace {

using H = HumanoidJoint;

// 1 / max(gap, eps)^k: a touch or a penetration (gap <= 0) has the largest weight, 1 / eps^k.
float proximity(const EgocentricParams& params, float gap_m) {
  return 1.0f / std::pow(std::max(gap_m, params.proximity_epsilon_m), params.proximity_exponent);
}

// One batch's nearest pairs, in columns: the signed distance between the effector's axis
// and the element's surface, the unit direction from the surface towards the axis, the
// element's outward normal there, and the parameter s of the axis's point base + s axis.
struct PairColumns {
  const float *signed_distance_m, *direction_x, *direction_y, *direction_z, *normal_x, *normal_y,
      *normal_z, *s;
};

// The directions, gaps and unnormalised weights of n elements from their nearest pairs,
// stored from element `first` on, in one loop that GCC vectorises (see
// simd/vector_clones.h). k = 2 (the default) and k = 1 need no pow(), which would dominate
// the encoding; other exponents are finished by a scalar pass.
EGOREACH_VECTOR_CLONES void element_terms(int n, PairColumns pairs, float radius_m,
                                          const EgocentricParams& params, int first,
                                          EgocentricCoordinates& out) {
  const float* __restrict distance = pairs.signed_distance_m;
  const float* __restrict ux = pairs.direction_x;
  const float* __restrict uy = pairs.direction_y;
  const float* __restrict uz = pairs.direction_z;
  const float* __restrict nx = pairs.normal_x;
  const float* __restrict ny = pairs.normal_y;
  const float* __restrict nz = pairs.normal_z;
  const float* __restrict hs = pairs.s;
  float* __restrict dx = out.direction_x.data() + first;
  float* __restrict dy = out.direction_y.data() + first;
  float* __restrict dz = out.direction_z.data() + first;
  float* __restrict gap_m = out.gap_m.data() + first;
  float* __restrict weight = out.weight.data() + first;
  float* __restrict effector_param = out.effector_param.data() + first;
  const float epsilon_m = params.proximity_epsilon_m;
  const float orthogonality_epsilon = params.orthogonality_epsilon;
  // 1 / clamped gap, squared by multiplying with itself (k = 2) or kept (k = 1).
  const float square = params.proximity_exponent == 2.0f ? 1.0f : 0.0f;
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const float gap = distance[i] - radius_m;
    const float inverse_clamped = 1.0f / std::max(gap, epsilon_m);
    const float inverse_power = inverse_clamped * (square * inverse_clamped + (1.0f - square));
    const float orthogonality =
        std::max(nx[i] * ux[i] + ny[i] * uy[i] + nz[i] * uz[i], orthogonality_epsilon);
    dx[i] = ux[i], dy[i] = uy[i], dz[i] = uz[i];
    gap_m[i] = gap;
    weight[i] = inverse_power * orthogonality;
    effector_param[i] = hs[i];
  }
  if (params.proximity_exponent != 2.0f && params.proximity_exponent != 1.0f) {
    for (int i = 0; i < n; ++i)  // from 1 / gap to 1 / gap^k
      weight[i] *= proximity(params, gap_m[i]) * std::max(gap_m[i], epsilon_m);
  }
}

// lambda_i = weight_i / sum over the encoded elements; 0 for the others.
EGOREACH_VECTOR_CLONES void normalise_weights(int n, const float* included_in, float inverse_sum,
                                              float* weight_inout) {
  const float* __restrict included = included_in;
  float* __restrict weight = weight_inout;
#pragma GCC ivdep
  for (int i = 0; i < n; ++i)
    weight[i] *= included[i] * inverse_sum;
}

// Eight floats added lane by lane (GCC vector extension): a sum in a fixed order, so
// that the result does not depend on which clone runs.
using Lanes = float __attribute__((vector_size(8 * sizeof(float))));

// sum_i lambda_i (f(|v_i|) - |v_i|) dir_i and sum_i lambda_i over every element, for the
// linear gain f(d) = factor d; a touch or a penetration is never distorted.
EGOREACH_VECTOR_CLONES glm::vec4 linear_displacement_sum(const EgocentricCoordinates& c,
                                                         float factor) {
  const int n = static_cast<int>(c.weight.size());
  constexpr int kLanes = 8;
  const int whole = n - n % kLanes;
  Lanes sx{}, sy{}, sz{}, sw{};
  for (int i = 0; i < whole; i += kLanes) {
    Lanes gap, weight, dx, dy, dz;
    std::memcpy(&gap, c.gap_m.data() + i, sizeof gap);
    std::memcpy(&weight, c.weight.data() + i, sizeof weight);
    std::memcpy(&dx, c.direction_x.data() + i, sizeof dx);
    std::memcpy(&dy, c.direction_y.data() + i, sizeof dy);
    std::memcpy(&dz, c.direction_z.data() + i, sizeof dz);
    const Lanes shift = gap > 0.0f ? weight * (factor - 1.0f) * gap : Lanes{};
    sx += shift * dx;
    sy += shift * dy;
    sz += shift * dz;
    sw += weight;
  }
  glm::vec4 sum(0.0f);
  for (int j = 0; j < kLanes; ++j)
    sum += glm::vec4(sx[j], sy[j], sz[j], sw[j]);
  for (int i = whole; i < n; ++i) {
    const float gap = c.gap_m[i];
    const float shift = gap > 0.0f ? c.weight[i] * (factor - 1.0f) * gap : 0.0f;
    sum += glm::vec4(shift * c.direction_x[i], shift * c.direction_y[i], shift * c.direction_z[i],
                     c.weight[i]);
  }
  return sum;
}

// Element e's surface point x_i, its outward normal and its local parameters.
struct SurfaceSample {
  glm::vec3 point_m;
  glm::vec3 normal;
  glm::vec3 param;  // barycentric or (t, 0, 0)
};

SurfaceSample surface_sample(const BodyModel& body, const BodyState& state,
                             const EgocentricCoordinates& coordinates, int element) {
  if (body.is_triangle(element)) {
    const TriangleBatch::Hits& h = coordinates.triangle_hits;
    return {{h.x[element], h.y[element], h.z[element]},
            state.triangle_batch.normal(element),
            {1.0f - h.v[element] - h.w[element], h.v[element], h.w[element]}};
  }
  const int c = element - static_cast<int>(body.triangles.size());
  const CapsuleBatch::Hits& h = coordinates.capsule_hits;
  return {{h.x[c], h.y[c], h.z[c]}, {h.normal_x[c], h.normal_y[c], h.normal_z[c]}, {h.t[c], 0, 0}};
}

glm::vec3 to_local(const glm::mat3& frame, glm::vec3 v) {
  return {glm::dot(frame[0], v), glm::dot(frame[1], v), glm::dot(frame[2], v)};
}

glm::mat3 element_frame(const BodyModel& body, const BodyState& state, int element) {
  if (body.is_triangle(element))
    return state.triangle_frames[element];
  return state.capsule_frame(element - static_cast<int>(body.triangles.size()));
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

ElementCoordinate EgocentricCoordinates::at(int e) const {
  const bool local = !surface_param.empty();
  return {e,
          local ? surface_param[e] : glm::vec3(0.0f),
          local ? normal_local[e] : glm::vec3(0.0f),
          local ? direction_local[e] : glm::vec3(0.0f),
          {direction_x[e], direction_y[e], direction_z[e]},
          gap_m[e],
          effector_param[e],
          weight[e],
          path_length_m[e]};
}

void reserve_coordinates(const BodyModel& body, EgocentricCoordinates& out) {
  const int n = body.element_count();
  out.elements.reserve(n);
  for (std::vector<float>* column :
       {&out.weight, &out.gap_m, &out.effector_param, &out.path_length_m, &out.direction_x,
        &out.direction_y, &out.direction_z, &out.included})
    column->assign(n, 0.0f);
  for (std::vector<glm::vec3>* column :
       {&out.surface_param, &out.normal_local, &out.direction_local})
    column->clear();  // sized by the first encoding with local parameters
  out.triangle_hits.resize(static_cast<int>(body.triangles.size()));
  out.capsule_hits.resize(static_cast<int>(body.capsules.size()));
}

void encode_effector(const BodyModel& body, const BodyState& state, Effector effector,
                     const EgocentricParams& params, EgocentricCoordinates& out) {
  assert(!params.local_parameters || state.has_frames());
  const EffectorShape& shape = body.effector(effector);
  const int e = static_cast<int>(effector);
  const glm::vec3 base = state.effector_base_world_m[e];
  const glm::vec3 axis = state.effector_axis_world_m[e];
  const int n = body.element_count();

  if (static_cast<int>(out.weight.size()) != n)
    reserve_coordinates(body, out);  // first use without reserve_coordinates()
  out.effector = effector;
  out.elements.assign(shape.elements.begin(), shape.elements.end());  // within capacity
  std::fill(out.included.begin(), out.included.end(), 0.0f);
  for (const int element : shape.elements)
    out.included[element] = 1.0f;

  // Every element at once (the few the effector is not encoded against cost less than
  // picking them out): the exact signed distance between the effector's axis and the
  // element. Decoding is exact for any point of the axis, nearest or not; the pair matters
  // for the gap, which the distortion scales, and its sign, which keeps a touch a touch.
  const TriangleBatch& triangles = state.triangle_batch;
  const CapsuleBatch& capsules = state.capsule_batch;
  TriangleBatch::Hits& th = out.triangle_hits;
  CapsuleBatch::Hits& ch = out.capsule_hits;
  triangles.closest_to_segment(base, axis, th);
  capsules.closest_to_segment(base, axis, ch);
  element_terms(triangles.size(),
                {th.signed_distance_m.data(), th.direction_x.data(), th.direction_y.data(),
                 th.direction_z.data(), triangles.normal_x(), triangles.normal_y(),
                 triangles.normal_z(), th.s.data()},
                shape.radius_m, params, 0, out);
  element_terms(
      capsules.size(),
      {ch.signed_distance_m.data(), ch.normal_x.data(), ch.normal_y.data(), ch.normal_z.data(),
       ch.normal_x.data(), ch.normal_y.data(), ch.normal_z.data(), ch.s.data()},
      shape.radius_m, params, triangles.size(), out);

  // Four partial sums, so that the additions do not wait on one another.
  std::array<double, 4> weight_sum{};
  out.nearest_gap_m = INFINITY;
  out.nearest_element = -1;
  for (std::size_t k = 0; k < shape.elements.size(); ++k) {
    const int element = shape.elements[k];
    weight_sum[k % 4] += out.weight[element];
    if (out.gap_m[element] < out.nearest_gap_m) {
      out.nearest_gap_m = out.gap_m[element];
      out.nearest_element = element;
    }
  }
  const double total = (weight_sum[0] + weight_sum[1]) + (weight_sum[2] + weight_sum[3]);
  normalise_weights(n, out.included.data(), total > 0.0 ? static_cast<float>(1.0 / total) : 0.0f,
                    out.weight.data());

  std::fill(out.path_length_m.begin(), out.path_length_m.end(), 1.0f);
  if (!params.local_parameters && !params.normalise_by_path)
    return;
  if (params.local_parameters && static_cast<int>(out.surface_param.size()) != n) {
    out.surface_param.assign(n, glm::vec3(0.0f));  // once: the first local encoding
    out.normal_local.assign(n, glm::vec3(0.0f));
    out.direction_local.assign(n, glm::vec3(0.0f));
  }
  for (const int element : shape.elements) {
    const SurfaceSample x = surface_sample(body, state, out, element);
    const glm::vec3 direction(out.direction_x[element], out.direction_y[element],
                              out.direction_z[element]);
    if (params.local_parameters) {
      const glm::mat3 frame = element_frame(body, state, element);
      out.surface_param[element] = x.param;
      // Into the element's frame: the transpose of an orthonormal frame, as three dots.
      out.normal_local[element] =
          body.is_triangle(element) ? glm::vec3(0.0f, 0.0f, 1.0f) : to_local(frame, x.normal);
      out.direction_local[element] = to_local(frame, direction);
    }
    if (params.normalise_by_path) {
      out.path_length_m[element] = path_length_m(body, state, body.element_role(element),
                                                 effector_role(effector), x.point_m, direction);
    }
  }
}

glm::vec3 decode_effector(const BodyModel& body, const BodyState& state,
                          const EgocentricCoordinates& coordinates, const Distortion& distortion,
                          const EgocentricParams& params) {
  assert(params.local_parameters);  // decoding rebuilds every element from them
  assert(state.has_frames());
  const EffectorShape& shape = body.effector(coordinates.effector);
  const int e = static_cast<int>(coordinates.effector);
  const glm::vec3 axis = state.effector_axis_world_m[e];
  // Accumulate in double: the sum of ~50 weighted points must come back to 1e-6 m.
  // Dividing by the sum of the float weights removes their normalisation's rounding.
  glm::dvec3 goal(0.0);
  double weight_sum = 0.0;
  const bool linear = distortion.kind == DistortionKind::kLinearGain;
  const float linear_factor = linear ? static_cast<float>(gain_factor(distortion.gain_db)) : 1.0f;
  for (const int element : coordinates.elements) {
    const ElementCoordinate c = coordinates.at(element);
    const glm::mat3 frame = element_frame(body, state, element);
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
      surface_point = axis_point + body.capsules[k].radius_m * (frame * c.normal_local);
    }
    const glm::vec3 direction = frame * c.direction_local;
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
  if (distortion.kind == DistortionKind::kLinearGain) {
    const glm::vec4 sum =
        linear_displacement_sum(coordinates, static_cast<float>(gain_factor(distortion.gain_db)));
    return sum.w > 0.0f ? glm::vec3(sum) / sum.w : glm::vec3(0.0f);
  }
  glm::dvec3 displacement(0.0);
  double weight_sum = 0.0;
  for (const int e : coordinates.elements) {
    const float gap = coordinates.gap_m[e];
    weight_sum += coordinates.weight[e];
    if (gap <= 0.0f)
      continue;  // a touch or a penetration is never distorted
    const glm::dvec3 direction(coordinates.direction_x[e], coordinates.direction_y[e],
                               coordinates.direction_z[e]);
    displacement +=
        static_cast<double>(coordinates.weight[e] * (distortion.distorted_distance_m(gap) - gap)) *
        direction;
  }
  return weight_sum > 0.0 ? glm::vec3(displacement / weight_sum) : glm::vec3(0.0f);
}

}  // namespace egoreach
