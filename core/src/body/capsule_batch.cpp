#include "egoreach/core/body/capsule_batch.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "egoreach/core/body/closest_point.h"
#include "simd/vector_clones.h"

// As in triangle_batch.cpp: independent iterations (ivdep), selects on float comparisons
// only, so that GCC vectorises the loop (see simd/vector_clones.h).
namespace egoreach {

void CapsuleBatch::resize(int count) {
  for (std::vector<float>* column :
       {&start_x_, &start_y_, &start_z_, &axis_x_, &axis_y_, &axis_z_, &length_sq_,
        &inverse_length_sq_, &radius_m_, &across_x_, &across_y_, &across_z_})
    column->assign(count, 0.0f);
}

void CapsuleBatch::Hits::resize(int count) {
  for (std::vector<float>* column :
       {&x, &y, &z, &normal_x, &normal_y, &normal_z, &t, &s, &signed_distance_m})
    column->assign(count, 0.0f);
}

void CapsuleBatch::set(int i, glm::vec3 start, glm::vec3 end, float radius_m) {
  const glm::vec3 axis = end - start;
  const float length_sq = glm::dot(axis, axis);
  start_x_[i] = start.x, start_y_[i] = start.y, start_z_[i] = start.z;
  axis_x_[i] = axis.x, axis_y_[i] = axis.y, axis_z_[i] = axis.z;
  length_sq_[i] = length_sq;
  inverse_length_sq_[i] = length_sq > 0.0f ? 1.0f / length_sq : 0.0f;
  radius_m_[i] = radius_m;
  // Across the axis: its cross product with the x axis, or with the y axis when it lies
  // too close to x.
  const bool near_x = std::abs(axis.x) >= 0.6f * std::sqrt(length_sq);
  const glm::vec3 across =
      glm::cross(axis, near_x ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f));
  const float across_length = glm::length(across);
  const glm::vec3 unit_across =
      across_length > 0.0f ? across / across_length : glm::vec3(0.0f, 0.0f, 1.0f);
  across_x_[i] = unit_across.x, across_y_[i] = unit_across.y, across_z_[i] = unit_across.z;
}

EGOREACH_VECTOR_CLONES void CapsuleBatch::closest_to_segment(glm::vec3 start, glm::vec3 segment,
                                                             Hits& hits) const {
  const int n = size();
  const float* __restrict sx = start_x_.data();
  const float* __restrict sy = start_y_.data();
  const float* __restrict sz = start_z_.data();
  const float* __restrict ax = axis_x_.data();
  const float* __restrict ay = axis_y_.data();
  const float* __restrict az = axis_z_.data();
  const float* __restrict length_sq = length_sq_.data();
  const float* __restrict inverse_length_sq = inverse_length_sq_.data();
  const float* __restrict radius_m = radius_m_.data();
  const float* __restrict across_x = across_x_.data();
  const float* __restrict across_y = across_y_.data();
  const float* __restrict across_z = across_z_.data();
  float* __restrict out_x = hits.x.data();
  float* __restrict out_y = hits.y.data();
  float* __restrict out_z = hits.z.data();
  float* __restrict out_nx = hits.normal_x.data();
  float* __restrict out_ny = hits.normal_y.data();
  float* __restrict out_nz = hits.normal_z.data();
  float* __restrict out_t = hits.t.data();
  float* __restrict out_s = hits.s.data();
  float* __restrict out_distance = hits.signed_distance_m.data();
  const float segment_sq = glm::dot(segment, segment);
  const float inverse_segment_sq = segment_sq > 0.0f ? 1.0f / segment_sq : 0.0f;
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const glm::vec3 axis_start(sx[i], sy[i], sz[i]);
    const glm::vec3 axis(ax[i], ay[i], az[i]);
    const SegmentPair pair = closest_pair_of_segments(
        start, segment, inverse_segment_sq, axis_start, axis, length_sq[i], inverse_length_sq[i]);
    const glm::vec3 axis_point = axis_start + pair.t * axis;
    const glm::vec3 radial = start + pair.s * segment - axis_point;
    const float distance = std::sqrt(pair.distance_sq);
    const float inverse_distance = 1.0f / distance;
    const bool off_axis = distance > 1e-7f;
    const float nx = off_axis ? radial.x * inverse_distance : across_x[i];
    const float ny = off_axis ? radial.y * inverse_distance : across_y[i];
    const float nz = off_axis ? radial.z * inverse_distance : across_z[i];
    out_nx[i] = nx, out_ny[i] = ny, out_nz[i] = nz;
    out_t[i] = pair.t;
    out_s[i] = pair.s;
    out_x[i] = axis_point.x + radius_m[i] * nx;
    out_y[i] = axis_point.y + radius_m[i] * ny;
    out_z[i] = axis_point.z + radius_m[i] * nz;
    out_distance[i] = distance - radius_m[i];
  }
}

}  // namespace egoreach
