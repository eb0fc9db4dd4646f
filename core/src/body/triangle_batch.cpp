#include "egoreach/core/body/triangle_batch.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "simd/segment_query.h"
#include "simd/vector_clones.h"

// The loops below have no dependence between iterations (ivdep) and select on float
// comparisons only: in this form GCC vectorises them (see simd/vector_clones.h).
namespace egoreach {
namespace {

float unit_clamp(float x) {
  return std::min(std::max(x, 0.0f), 1.0f);
}

}  // namespace

void TriangleBatch::resize(int count) {
  count_ = count;
  for (std::vector<float>* column :
       {&ax_,  &ay_,  &az_,      &bx_,      &by_,      &bz_,  &cx_,  &cy_,  &cz_,  &abx_, &aby_,
        &abz_, &acx_, &acy_,     &acz_,     &bcx_,     &bcy_, &bcz_, &dbx_, &dby_, &dbz_, &dcx_,
        &dcy_, &dcz_, &inv_ab2_, &inv_ac2_, &inv_bc2_, &nx_,  &ny_,  &nz_,  &face_}) {
    column->assign(padded(count), 0.0f);
  }
}

void TriangleBatch::Hits::resize(int count) {
  for (std::vector<float>* column : {&x, &y, &z, &v, &w, &s})
    column->assign(padded(count), 0.0f);
}

void TriangleBatch::set_corners(int i, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  ax_[i] = a.x, ay_[i] = a.y, az_[i] = a.z;
  bx_[i] = b.x, by_[i] = b.y, bz_[i] = b.z;
  cx_[i] = c.x, cy_[i] = c.y, cz_[i] = c.z;
}

EGOREACH_VECTOR_CLONES void TriangleBatch::prepare() {
  const int n = padded(size());
  const float* __restrict ax = ax_.data();
  const float* __restrict ay = ay_.data();
  const float* __restrict az = az_.data();
  const float* __restrict bx = bx_.data();
  const float* __restrict by = by_.data();
  const float* __restrict bz = bz_.data();
  const float* __restrict cx = cx_.data();
  const float* __restrict cy = cy_.data();
  const float* __restrict cz = cz_.data();
  float* __restrict abx = abx_.data();
  float* __restrict aby = aby_.data();
  float* __restrict abz = abz_.data();
  float* __restrict acx = acx_.data();
  float* __restrict acy = acy_.data();
  float* __restrict acz = acz_.data();
  float* __restrict bcx = bcx_.data();
  float* __restrict bcy = bcy_.data();
  float* __restrict bcz = bcz_.data();
  float* __restrict dbx = dbx_.data();
  float* __restrict dby = dby_.data();
  float* __restrict dbz = dbz_.data();
  float* __restrict dcx = dcx_.data();
  float* __restrict dcy = dcy_.data();
  float* __restrict dcz = dcz_.data();
  float* __restrict inv_ab2 = inv_ab2_.data();
  float* __restrict inv_ac2 = inv_ac2_.data();
  float* __restrict inv_bc2 = inv_bc2_.data();
  float* __restrict nx = nx_.data();
  float* __restrict ny = ny_.data();
  float* __restrict nz = nz_.data();
  float* __restrict face = face_.data();
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const float e1x = bx[i] - ax[i], e1y = by[i] - ay[i], e1z = bz[i] - az[i];
    const float e2x = cx[i] - ax[i], e2y = cy[i] - ay[i], e2z = cz[i] - az[i];
    abx[i] = e1x, aby[i] = e1y, abz[i] = e1z;
    acx[i] = e2x, acy[i] = e2y, acz[i] = e2z;
    const float e3x = e2x - e1x, e3y = e2y - e1y, e3z = e2z - e1z;
    bcx[i] = e3x, bcy[i] = e3y, bcz[i] = e3z;
    const float d00 = e1x * e1x + e1y * e1y + e1z * e1z;
    const float d01 = e1x * e2x + e1y * e2y + e1z * e2z;
    const float d11 = e2x * e2x + e2y * e2y + e2z * e2z;
    const float d22 = e3x * e3x + e3y * e3y + e3z * e3z;
    const float det = d00 * d11 - d01 * d01;
    // Not collinear, relative to the edges' lengths (this also excludes zero-length edges).
    // A degenerate triangle has no face: only its edges, as in Ericson's test.
    const float proper = det - 1e-12f * d00 * d11;
    face[i] = proper > 0.0f ? 1.0f : -1.0f;
    const float inverse_det = 1.0f / det;
    dbx[i] = proper > 0.0f ? (d11 * e1x - d01 * e2x) * inverse_det : 0.0f;
    dby[i] = proper > 0.0f ? (d11 * e1y - d01 * e2y) * inverse_det : 0.0f;
    dbz[i] = proper > 0.0f ? (d11 * e1z - d01 * e2z) * inverse_det : 0.0f;
    dcx[i] = proper > 0.0f ? (d00 * e2x - d01 * e1x) * inverse_det : 0.0f;
    dcy[i] = proper > 0.0f ? (d00 * e2y - d01 * e1y) * inverse_det : 0.0f;
    dcz[i] = proper > 0.0f ? (d00 * e2z - d01 * e1z) * inverse_det : 0.0f;
    inv_ab2[i] = d00 > 0.0f ? 1.0f / d00 : 0.0f;  // a zero-length edge is its first point
    inv_ac2[i] = d11 > 0.0f ? 1.0f / d11 : 0.0f;
    inv_bc2[i] = d22 > 0.0f ? 1.0f / d22 : 0.0f;
    const float mx = e1y * e2z - e1z * e2y, my = e1z * e2x - e1x * e2z, mz = e1x * e2y - e1y * e2x;
    const float length = std::sqrt(mx * mx + my * my + mz * mz);
    const float inverse_length = 1.0f / length;
    nx[i] = length > 1e-9f ? mx * inverse_length : 0.0f;
    ny[i] = length > 1e-9f ? my * inverse_length : 0.0f;
    nz[i] = length > 1e-9f ? mz * inverse_length : 1.0f;
  }
}

template <bool kFromPairedPoint>
EGOREACH_VECTOR_CLONES void TriangleBatch::project(glm::vec3 point, const SegmentQuery& segment,
                                                   Hits& hits) const {
  const int n = padded(size());
  const float* __restrict ax = ax_.data();
  const float* __restrict ay = ay_.data();
  const float* __restrict az = az_.data();
  const float* __restrict abx = abx_.data();
  const float* __restrict aby = aby_.data();
  const float* __restrict abz = abz_.data();
  const float* __restrict acx = acx_.data();
  const float* __restrict acy = acy_.data();
  const float* __restrict acz = acz_.data();
  const float* __restrict bcx = bcx_.data();
  const float* __restrict bcy = bcy_.data();
  const float* __restrict bcz = bcz_.data();
  const float* __restrict dbx = dbx_.data();
  const float* __restrict dby = dby_.data();
  const float* __restrict dbz = dbz_.data();
  const float* __restrict dcx = dcx_.data();
  const float* __restrict dcy = dcy_.data();
  const float* __restrict dcz = dcz_.data();
  const float* __restrict inv_ab2 = inv_ab2_.data();
  const float* __restrict inv_ac2 = inv_ac2_.data();
  const float* __restrict inv_bc2 = inv_bc2_.data();
  const float* __restrict face = face_.data();
  float* __restrict out_x = hits.x.data();
  float* __restrict out_y = hits.y.data();
  float* __restrict out_z = hits.z.data();
  float* __restrict out_v = hits.v.data();
  float* __restrict out_w = hits.w.data();
  float* __restrict out_s = hits.s.data();  // read first when kFromPairedPoint
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const glm::vec3 query = kFromPairedPoint ? segment.point_at(out_s[i]) : point;
    const float apx = query.x - ax[i], apy = query.y - ay[i], apz = query.z - az[i];
    const float v = dbx[i] * apx + dby[i] * apy + dbz[i] * apz;
    const float w = dcx[i] * apx + dcy[i] * apy + dcz[i] * apz;
    const float u = 1.0f - v - w;
    // Edge ab, a candidate when p projects beyond it (w < 0).
    const float s1 = unit_clamp((apx * abx[i] + apy * aby[i] + apz * abz[i]) * inv_ab2[i]);
    const float e1x = apx - s1 * abx[i], e1y = apy - s1 * aby[i], e1z = apz - s1 * abz[i];
    const float d1 = std::min(w, face[i]) < 0.0f ? e1x * e1x + e1y * e1y + e1z * e1z : INFINITY;
    // Edge ac (v < 0).
    const float s2 = unit_clamp((apx * acx[i] + apy * acy[i] + apz * acz[i]) * inv_ac2[i]);
    const float e2x = apx - s2 * acx[i], e2y = apy - s2 * acy[i], e2z = apz - s2 * acz[i];
    const float d2 = std::min(v, face[i]) < 0.0f ? e2x * e2x + e2y * e2y + e2z * e2z : INFINITY;
    // Edge bc (u < 0), from b = a + ab.
    const float bpx = apx - abx[i], bpy = apy - aby[i], bpz = apz - abz[i];
    const float s3 = unit_clamp((bpx * bcx[i] + bpy * bcy[i] + bpz * bcz[i]) * inv_bc2[i]);
    const float e3x = bpx - s3 * bcx[i], e3y = bpy - s3 * bcy[i], e3z = bpz - s3 * bcz[i];
    const float d3 = std::min(u, face[i]) < 0.0f ? e3x * e3x + e3y * e3y + e3z * e3z : INFINITY;

    const float nearest = std::min(d1, std::min(d2, d3));
    const float edge_v = d1 == nearest ? s1 : (d2 == nearest ? 0.0f : 1.0f - s3);
    const float edge_w = d1 == nearest ? 0.0f : (d2 == nearest ? s2 : s3);
    const float smallest_weight = std::min(std::min(u, face[i]), std::min(v, w));
    const float v_out = smallest_weight >= 0.0f ? v : edge_v;  // inside: the projection
    const float w_out = smallest_weight >= 0.0f ? w : edge_w;
    const glm::vec3 hit(ax[i] + v_out * abx[i] + w_out * acx[i],
                        ay[i] + v_out * aby[i] + w_out * acy[i],
                        az[i] + v_out * abz[i] + w_out * acz[i]);
    out_v[i] = v_out;
    out_w[i] = w_out;
    out_x[i] = hit.x, out_y[i] = hit.y, out_z[i] = hit.z;
    out_s[i] = segment.parameter_of(hit);
  }
}

void TriangleBatch::closest_to_segment(glm::vec3 start, glm::vec3 segment, glm::vec3 first,
                                       Hits& hits) const {
  const SegmentQuery query(start, segment);
  project<false>(first, query, hits);
  project<true>(first, query, hits);
}

}  // namespace egoreach
