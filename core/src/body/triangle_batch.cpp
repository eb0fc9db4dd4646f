#include "egoreach/core/body/triangle_batch.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "egoreach/core/body/closest_point.h"

namespace egoreach {
namespace {

float unit_clamp(float x) {
  return std::min(std::max(x, 0.0f), 1.0f);
}

struct BatchArrays {
  const float *ax, *ay, *az, *abx, *aby, *abz, *acx, *acy, *acz, *bcx, *bcy, *bcz;
  const float *dbx, *dby, *dbz, *dcx, *dcy, *dcz, *inv_ab2, *inv_ac2, *inv_bc2;
};

// The kernel on plain restrict pointers, with selects on float comparisons only: in this
// form GCC vectorises it (this file is built with -O3 -fno-trapping-math, see
// CMakeLists.txt; the loop computes every candidate unconditionally, so no trap is hidden).
void closest_points_kernel(int n, float px, float py, float pz, const BatchArrays& t,
                           float* __restrict out_x, float* __restrict out_y,
                           float* __restrict out_z, float* __restrict out_v,
                           float* __restrict out_w) {
  const float* __restrict ax = t.ax;
  const float* __restrict ay = t.ay;
  const float* __restrict az = t.az;
  const float* __restrict abx = t.abx;
  const float* __restrict aby = t.aby;
  const float* __restrict abz = t.abz;
  const float* __restrict acx = t.acx;
  const float* __restrict acy = t.acy;
  const float* __restrict acz = t.acz;
  const float* __restrict bcx = t.bcx;
  const float* __restrict bcy = t.bcy;
  const float* __restrict bcz = t.bcz;
  const float* __restrict dbx = t.dbx;
  const float* __restrict dby = t.dby;
  const float* __restrict dbz = t.dbz;
  const float* __restrict dcx = t.dcx;
  const float* __restrict dcy = t.dcy;
  const float* __restrict dcz = t.dcz;
  const float* __restrict inv_ab2 = t.inv_ab2;
  const float* __restrict inv_ac2 = t.inv_ac2;
  const float* __restrict inv_bc2 = t.inv_bc2;
  for (int i = 0; i < n; ++i) {
    const float apx = px - ax[i], apy = py - ay[i], apz = pz - az[i];
    const float v = dbx[i] * apx + dby[i] * apy + dbz[i] * apz;
    const float w = dcx[i] * apx + dcy[i] * apy + dcz[i] * apz;
    const float u = 1.0f - v - w;
    // Edge ab, a candidate when p projects beyond it (w < 0).
    const float s1 = unit_clamp((apx * abx[i] + apy * aby[i] + apz * abz[i]) * inv_ab2[i]);
    const float e1x = apx - s1 * abx[i], e1y = apy - s1 * aby[i], e1z = apz - s1 * abz[i];
    const float d1 = w < 0.0f ? e1x * e1x + e1y * e1y + e1z * e1z : INFINITY;
    // Edge ac (v < 0).
    const float s2 = unit_clamp((apx * acx[i] + apy * acy[i] + apz * acz[i]) * inv_ac2[i]);
    const float e2x = apx - s2 * acx[i], e2y = apy - s2 * acy[i], e2z = apz - s2 * acz[i];
    const float d2 = v < 0.0f ? e2x * e2x + e2y * e2y + e2z * e2z : INFINITY;
    // Edge bc (u < 0), from b = a + ab.
    const float bpx = apx - abx[i], bpy = apy - aby[i], bpz = apz - abz[i];
    const float s3 = unit_clamp((bpx * bcx[i] + bpy * bcy[i] + bpz * bcz[i]) * inv_bc2[i]);
    const float e3x = bpx - s3 * bcx[i], e3y = bpy - s3 * bcy[i], e3z = bpz - s3 * bcz[i];
    const float d3 = u < 0.0f ? e3x * e3x + e3y * e3y + e3z * e3z : INFINITY;

    const float nearest = std::min(d1, std::min(d2, d3));
    const float edge_v = d1 == nearest ? s1 : (d2 == nearest ? 0.0f : 1.0f - s3);
    const float edge_w = d1 == nearest ? 0.0f : (d2 == nearest ? s2 : s3);
    const float smallest_weight = std::min(u, std::min(v, w));
    const float v_out = smallest_weight >= 0.0f ? v : edge_v;  // inside: the projection
    const float w_out = smallest_weight >= 0.0f ? w : edge_w;
    out_v[i] = v_out;
    out_w[i] = w_out;
    out_x[i] = ax[i] + v_out * abx[i] + w_out * acx[i];
    out_y[i] = ay[i] + v_out * aby[i] + w_out * acy[i];
    out_z[i] = az[i] + v_out * abz[i] + w_out * acz[i];
  }
}

}  // namespace

void TriangleBatch::resize(int count) {
  for (std::vector<float>* column :
       {&ax_,  &ay_,  &az_,  &abx_, &aby_, &abz_, &acx_, &acy_,     &acz_,     &bcx_,    &bcy_,
        &bcz_, &dbx_, &dby_, &dbz_, &dcx_, &dcy_, &dcz_, &inv_ab2_, &inv_ac2_, &inv_bc2_}) {
    column->assign(count, 0.0f);
  }
  degenerate_.clear();
  degenerate_.reserve(count);
}

void TriangleBatch::Hits::resize(int count) {
  for (std::vector<float>* column : {&x, &y, &z, &v, &w})
    column->assign(count, 0.0f);
}

void TriangleBatch::set(int i, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 ab = b - a, ac = c - a, bc = c - b;
  ax_[i] = a.x, ay_[i] = a.y, az_[i] = a.z;
  abx_[i] = ab.x, aby_[i] = ab.y, abz_[i] = ab.z;
  acx_[i] = ac.x, acy_[i] = ac.y, acz_[i] = ac.z;
  bcx_[i] = bc.x, bcy_[i] = bc.y, bcz_[i] = bc.z;
  const float d00 = glm::dot(ab, ab), d01 = glm::dot(ab, ac), d11 = glm::dot(ac, ac);
  const float det = d00 * d11 - d01 * d01;
  std::erase(degenerate_, i);
  glm::vec3 dual_b(0.0f), dual_c(0.0f);
  if (det > 1e-12f * d00 * d11 && d00 > 0.0f && d11 > 0.0f) {
    dual_b = (d11 * ab - d01 * ac) / det;
    dual_c = (d00 * ac - d01 * ab) / det;
    inv_ab2_[i] = 1.0f / d00;
    inv_ac2_[i] = 1.0f / d11;
    inv_bc2_[i] = 1.0f / glm::dot(bc, bc);
  } else {
    inv_ab2_[i] = inv_ac2_[i] = inv_bc2_[i] = 0.0f;
    degenerate_.push_back(i);  // within the reserved capacity
  }
  dbx_[i] = dual_b.x, dby_[i] = dual_b.y, dbz_[i] = dual_b.z;
  dcx_[i] = dual_c.x, dcy_[i] = dual_c.y, dcz_[i] = dual_c.z;
}

void TriangleBatch::closest_points(glm::vec3 p, Hits& hits) const {
  const BatchArrays arrays{
      ax_.data(),      ay_.data(),      az_.data(),     abx_.data(), aby_.data(), abz_.data(),
      acx_.data(),     acy_.data(),     acz_.data(),    bcx_.data(), bcy_.data(), bcz_.data(),
      dbx_.data(),     dby_.data(),     dbz_.data(),    dcx_.data(), dcy_.data(), dcz_.data(),
      inv_ab2_.data(), inv_ac2_.data(), inv_bc2_.data()};
  closest_points_kernel(size(), p.x, p.y, p.z, arrays, hits.x.data(), hits.y.data(), hits.z.data(),
                        hits.v.data(), hits.w.data());
  for (const int i : degenerate_) {
    const glm::vec3 a(ax_[i], ay_[i], az_[i]);
    const TrianglePoint hit = closest_point_on_triangle(
        p, a, a + glm::vec3(abx_[i], aby_[i], abz_[i]), a + glm::vec3(acx_[i], acy_[i], acz_[i]));
    hits.x[i] = hit.point_m.x, hits.y[i] = hit.point_m.y, hits.z[i] = hit.point_m.z;
    hits.v[i] = hit.barycentric.y, hits.w[i] = hit.barycentric.z;
  }
}

}  // namespace egoreach
