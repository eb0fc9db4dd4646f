#include "egoreach/core/body/triangle_batch.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "egoreach/core/body/closest_point.h"
#include "simd/vector_clones.h"

// The loops below have no dependence between iterations (ivdep) and select on float
// comparisons only: in this form GCC vectorises them (see simd/vector_clones.h).
namespace egoreach {
namespace {

// Narrows [lo, hi] to the parameters s where g0 + s gd >= 0 (a barycentric weight along the
// segment); a constant negative weight leaves no parameter at all.
inline void keep_non_negative(float g0, float gd, float& lo, float& hi) {
  const float root = -g0 / gd;  // unused when gd = 0
  lo = gd > 0.0f ? std::max(lo, root) : lo;
  hi = gd < 0.0f ? std::min(hi, root) : hi;
  hi = ((gd == 0.0f) & (g0 < 0.0f)) ? -1.0f : hi;
}

}  // namespace

void TriangleBatch::resize(int count) {
  count_ = count;
  for (std::vector<float>* column :
       {&ax_,      &ay_,      &az_,      &abx_,     &aby_,     &abz_, &acx_, &acy_,
        &acz_,     &bcx_,     &bcy_,     &bcz_,     &dbx_,     &dby_, &dbz_, &dcx_,
        &dcy_,     &dcz_,     &inv_ab2_, &inv_ac2_, &inv_bc2_, &nx_,  &ny_,  &nz_,
        &face_,    &bx_,      &by_,      &bz_,      &cx_,      &cy_,  &cz_,  &depth_a_,
        &depth_b_, &depth_c_, &ab2_,     &ac2_,     &bc2_}) {
    column->assign(padded(count), 0.0f);
  }
}

void TriangleBatch::Hits::resize(int count) {
  for (std::vector<float>* column :
       {&x, &y, &z, &v, &w, &s, &signed_distance_m, &direction_x, &direction_y, &direction_z})
    column->assign(padded(count), 0.0f);
}

void TriangleBatch::set_corners(int i, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  ax_[i] = a.x, ay_[i] = a.y, az_[i] = a.z;
  bx_[i] = b.x, by_[i] = b.y, bz_[i] = b.z;
  cx_[i] = c.x, cy_[i] = c.y, cz_[i] = c.z;
}

void TriangleBatch::set_inside_depths(int i, const std::array<float, 3>& depth_m) {
  depth_a_[i] = depth_m[0], depth_b_[i] = depth_m[1], depth_c_[i] = depth_m[2];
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
  float* __restrict ab2 = ab2_.data();
  float* __restrict ac2 = ac2_.data();
  float* __restrict bc2 = bc2_.data();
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
    const float d11 = e2x * e2x + e2y * e2y + e2z * e2z;
    const float d22 = e3x * e3x + e3y * e3y + e3z * e3z;
    // m = ab x ac. The dual basis of the plane (db . ab = 1, db . ac = 0, and the other way
    // round for dc) as cross products with m, over |m|^2 = (ab.ab)(ac.ac) - (ab.ac)^2:
    // without the cancellations of the Gram form, which would cost a thin triangle its
    // precision.
    const float mx = e1y * e2z - e1z * e2y, my = e1z * e2x - e1x * e2z, mz = e1x * e2y - e1y * e2x;
    const float det = mx * mx + my * my + mz * mz;
    // Not collinear, relative to the edges' lengths (this also excludes zero-length edges).
    const float proper = det - 1e-10f * d00 * d11;
    face[i] = proper > 0.0f ? 1.0f : -1.0f;
    const float inverse_det = proper > 0.0f ? 1.0f / det : 0.0f;
    dbx[i] = (e2y * mz - e2z * my) * inverse_det;  // (ac x m) / |m|^2
    dby[i] = (e2z * mx - e2x * mz) * inverse_det;
    dbz[i] = (e2x * my - e2y * mx) * inverse_det;
    dcx[i] = (my * e1z - mz * e1y) * inverse_det;  // (m x ab) / |m|^2
    dcy[i] = (mz * e1x - mx * e1z) * inverse_det;
    dcz[i] = (mx * e1y - my * e1x) * inverse_det;
    ab2[i] = d00, ac2[i] = d11, bc2[i] = d22;
    inv_ab2[i] = d00 > 0.0f ? 1.0f / d00 : 0.0f;  // a zero-length edge is its first point
    inv_ac2[i] = d11 > 0.0f ? 1.0f / d11 : 0.0f;
    inv_bc2[i] = d22 > 0.0f ? 1.0f / d22 : 0.0f;
    const float length = std::sqrt(det);
    const float inverse_length = 1.0f / length;
    nx[i] = length > 1e-9f ? mx * inverse_length : 0.0f;
    ny[i] = length > 1e-9f ? my * inverse_length : 0.0f;
    nz[i] = length > 1e-9f ? mz * inverse_length : 1.0f;
  }
}

EGOREACH_VECTOR_CLONES void TriangleBatch::closest_to_segment(glm::vec3 start, glm::vec3 segment,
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
  const float* __restrict ab2 = ab2_.data();
  const float* __restrict ac2 = ac2_.data();
  const float* __restrict bc2 = bc2_.data();
  const float* __restrict nx = nx_.data();
  const float* __restrict ny = ny_.data();
  const float* __restrict nz = nz_.data();
  const float* __restrict face = face_.data();
  const float* __restrict depth_a = depth_a_.data();
  const float* __restrict depth_b = depth_b_.data();
  const float* __restrict depth_c = depth_c_.data();
  float* __restrict out_x = hits.x.data();
  float* __restrict out_y = hits.y.data();
  float* __restrict out_z = hits.z.data();
  float* __restrict out_v = hits.v.data();
  float* __restrict out_w = hits.w.data();
  float* __restrict out_s = hits.s.data();
  float* __restrict out_distance = hits.signed_distance_m.data();
  float* __restrict out_dx = hits.direction_x.data();
  float* __restrict out_dy = hits.direction_y.data();
  float* __restrict out_dz = hits.direction_z.data();
  const float segment_sq = glm::dot(segment, segment);
  const float inverse_segment_sq = segment_sq > 0.0f ? 1.0f / segment_sq : 0.0f;
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const glm::vec3 a(ax[i], ay[i], az[i]);
    const glm::vec3 ab(abx[i], aby[i], abz[i]);
    const glm::vec3 ac(acx[i], acy[i], acz[i]);
    const glm::vec3 normal(nx[i], ny[i], nz[i]);
    const glm::vec3 db(dbx[i], dby[i], dbz[i]);
    const glm::vec3 dc(dcx[i], dcy[i], dcz[i]);
    const glm::vec3 ap = start - a;

    // Against the face. Along the segment, the height above the plane, the barycentric
    // weights and the inside depth are linear in s: the segment's points that project onto
    // the face are those of [lo, hi], its inside points those of [in_lo, in_hi] beneath the
    // face, and the extreme heights of each are at its ends.
    const float h0 = glm::dot(normal, ap), hd = glm::dot(normal, segment);
    const float v0 = glm::dot(db, ap), vd = glm::dot(db, segment);
    const float w0 = glm::dot(dc, ap), wd = glm::dot(dc, segment);
    const float u0 = 1.0f - v0 - w0, ud = -vd - wd;
    float lo = 0.0f, hi = 1.0f;
    keep_non_negative(u0, ud, lo, hi);
    keep_non_negative(v0, vd, lo, hi);
    keep_non_negative(w0, wd, lo, hi);
    const bool on_face = (face[i] > 0.0f) & (lo <= hi);
    // Inside: no deeper than the inside depth, i.e. depth(s) + height(s) >= 0.
    float in_lo = lo, in_hi = hi;
    keep_non_negative(u0 * depth_a[i] + v0 * depth_b[i] + w0 * depth_c[i] + h0,
                      ud * depth_a[i] + vd * depth_b[i] + wd * depth_c[i] + hd, in_lo, in_hi);
    const float h_in_lo = h0 + in_lo * hd, h_in_hi = h0 + in_hi * hd;
    const bool in_lo_deeper = h_in_lo <= h_in_hi;
    const float h_deepest = in_lo_deeper ? h_in_lo : h_in_hi;
    const bool inside = on_face & (in_lo <= in_hi) & (h_deepest < 0.0f);
    // Otherwise the prism's point nearest to the face: where the segment crosses it, or the
    // end of [lo, hi] with the smaller height (beneath the face: deeper than inside).
    const float h_lo = h0 + lo * hd, h_hi = h0 + hi * hd;
    const bool crosses = h_lo * h_hi <= 0.0f;
    const float s_cross = std::min(std::max(-h0 / hd, lo), hi);  // unused when hd = 0
    const bool lo_nearer = std::abs(h_lo) <= std::abs(h_hi);
    const float h_nearest = lo_nearer ? h_lo : h_hi;
    const float outside_distance = crosses ? 0.0f : std::abs(h_nearest);
    const float face_distance = inside ? h_deepest : outside_distance;
    const float s_deepest = in_lo_deeper ? in_lo : in_hi;
    const float s_crossing = hd != 0.0f ? s_cross : lo;
    const float s_nearest = lo_nearer ? lo : hi;
    const float s_outside = crosses ? s_crossing : s_nearest;
    const float face_s = inside ? s_deepest : s_outside;
    // The direction: along the normal, or against it from a point too deep to be inside.
    const float face_side = (inside | crosses | (h_nearest >= 0.0f)) ? 1.0f : -1.0f;

    // Against the edges ab, ac and bc = (b, c - b).
    const SegmentPair on_ab =
        closest_pair_of_segments(start, segment, inverse_segment_sq, a, ab, ab2[i], inv_ab2[i]);
    const SegmentPair on_ac =
        closest_pair_of_segments(start, segment, inverse_segment_sq, a, ac, ac2[i], inv_ac2[i]);
    const SegmentPair on_bc =
        closest_pair_of_segments(start, segment, inverse_segment_sq, a + ab,
                                 glm::vec3(bcx[i], bcy[i], bcz[i]), bc2[i], inv_bc2[i]);
    const bool ab_nearest = on_ab.distance_sq <= std::min(on_ac.distance_sq, on_bc.distance_sq);
    const bool ac_nearest = !ab_nearest & (on_ac.distance_sq <= on_bc.distance_sq);
    const float edge_distance_sq =
        ab_nearest ? on_ab.distance_sq : (ac_nearest ? on_ac.distance_sq : on_bc.distance_sq);
    const float edge_s = ab_nearest ? on_ab.s : (ac_nearest ? on_ac.s : on_bc.s);
    const float edge_v = ab_nearest ? on_ab.t : (ac_nearest ? 0.0f : 1.0f - on_bc.t);
    const float edge_w = ab_nearest ? 0.0f : (ac_nearest ? on_ac.t : on_bc.t);
    const float edge_distance = std::sqrt(edge_distance_sq);

    const bool face_wins = on_face & (face_distance <= edge_distance);
    const float s = face_wins ? face_s : edge_s;
    const float v = face_wins ? v0 + face_s * vd : edge_v;
    const float w = face_wins ? w0 + face_s * wd : edge_w;
    const glm::vec3 point = a + v * ab + w * ac;
    const glm::vec3 towards = start + s * segment - point;
    const float inverse_edge_distance = 1.0f / std::sqrt(glm::dot(towards, towards));
    // Where the segment meets an edge, the outward normal.
    const bool edge_direction = !face_wins & (edge_distance > 1e-7f);
    const float side = face_wins ? face_side : 1.0f;
    out_x[i] = point.x, out_y[i] = point.y, out_z[i] = point.z;
    out_v[i] = v;
    out_w[i] = w;
    out_s[i] = s;
    out_distance[i] = face_wins ? face_distance : edge_distance;
    out_dx[i] = edge_direction ? towards.x * inverse_edge_distance : side * normal.x;
    out_dy[i] = edge_direction ? towards.y * inverse_edge_distance : side * normal.y;
    out_dz[i] = edge_direction ? towards.z * inverse_edge_distance : side * normal.z;
  }
}

}  // namespace egoreach
