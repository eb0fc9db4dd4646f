#pragma once
// Double-precision references for the body's distances, written from their definitions
// and independent of core's closed forms: a convex minimisation by ternary search where
// the distance is convex, a point-by-point evaluation of the inside rule of
// triangle_batch.h elsewhere. Slow; for tests only. Units: metres.

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace egoreach::test {

using dvec3 = glm::dvec3;

inline double point_segment_distance(dvec3 p, dvec3 a, dvec3 b) {
  const dvec3 ab = b - a;
  const double length_sq = glm::dot(ab, ab);
  const double t = length_sq > 0.0 ? std::clamp(glm::dot(p - a, ab) / length_sq, 0.0, 1.0) : 0.0;
  return glm::distance(p, a + t * ab);
}

// Minimum of a convex function of s in [0, 1].
template <typename F>
inline double convex_minimum(F f) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (f(m1) <= f(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

// Distance between segments [p, p + d] and [q, q + e]: the distance from a point of the
// first to the second is convex along the first.
inline double segment_segment_distance(dvec3 p, dvec3 d, dvec3 q, dvec3 e) {
  return convex_minimum([&](double s) { return point_segment_distance(p + s * d, q, q + e); });
}

// Corners wound so that (b - a) x (c - a) points outwards, and the inside depth at each.
struct Triangle {
  dvec3 a, b, c;
  dvec3 inside_depth{0.0};
};

// Barycentric weights (of a, b, c) of p's projection onto the triangle's plane, by Cramer's
// rule on the 2 x 2 normal equations; nullopt for a degenerate triangle.
inline std::optional<dvec3> projection_weights(const Triangle& t, dvec3 p) {
  const dvec3 e1 = t.b - t.a, e2 = t.c - t.a, r = p - t.a;
  const double d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2);
  const double det = d00 * d11 - d01 * d01;
  if (!(det > 1e-10 * d00 * d11))
    return std::nullopt;
  const double v = (d11 * glm::dot(r, e1) - d01 * glm::dot(r, e2)) / det;
  const double w = (d00 * glm::dot(r, e2) - d01 * glm::dot(r, e1)) / det;
  return dvec3(1.0 - v - w, v, w);
}

inline dvec3 outward_normal(const Triangle& t) {
  return glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
}

inline double point_triangle_distance(const Triangle& t, dvec3 p) {
  const auto weights = projection_weights(t, p);
  if (weights && weights->x >= 0.0 && weights->y >= 0.0 && weights->z >= 0.0)
    return std::abs(glm::dot(p - t.a, outward_normal(t)));
  return std::min({point_segment_distance(p, t.a, t.b), point_segment_distance(p, t.b, t.c),
                   point_segment_distance(p, t.c, t.a)});
}

// The depth of p beneath the face when p is inside by triangle_batch.h's rule (in the
// prism, on the inner side, no deeper than the inside depth interpolated there),
// otherwise nullopt.
inline std::optional<double> inside_depth(const Triangle& t, dvec3 p) {
  const auto weights = projection_weights(t, p);
  if (!weights || weights->x < 0.0 || weights->y < 0.0 || weights->z < 0.0)
    return std::nullopt;
  const double depth = -glm::dot(p - t.a, outward_normal(t));
  if (depth <= 0.0 || depth > glm::dot(*weights, t.inside_depth))
    return std::nullopt;
  return depth;
}

// The segment's signed distance: the smallest over its points of -depth (inside) or the
// distance (outside). The inside points form an interval of s (linear constraints), so its
// extreme depth is at one of its ends: where a barycentric weight, the height or the
// height + inside depth changes sign along the segment. Those roots (and a dense sampling)
// are probed just inside; without an inside point, the distance is convex along s.
inline double reference_signed_distance(const Triangle& t, dvec3 p, dvec3 d) {
  std::vector<double> probes;
  for (int k = 0; k <= 1000; ++k)
    probes.push_back(k / 1000.0);
  if (const auto at_p = projection_weights(t, p)) {
    const dvec3 slope = *projection_weights(t, p + d) - *at_p;
    const dvec3 n = outward_normal(t);
    const double h0 = glm::dot(p - t.a, n), hd = glm::dot(d, n);
    const std::pair<double, double> linear[] = {
        {at_p->x, slope.x},
        {at_p->y, slope.y},
        {at_p->z, slope.z},
        {h0, hd},
        {h0 + glm::dot(*at_p, t.inside_depth), hd + glm::dot(slope, t.inside_depth)}};
    for (const auto& [value, change] : linear) {
      if (change == 0.0)
        continue;
      const double root = -value / change;
      for (const double offset : {-1e-12, 0.0, 1e-12}) {
        if (root + offset >= 0.0 && root + offset <= 1.0)
          probes.push_back(root + offset);
      }
    }
  }
  double deepest = 0.0;
  bool inside = false;
  for (const double s : probes) {
    if (const auto depth = inside_depth(t, p + s * d)) {
      inside = true;
      deepest = std::max(deepest, *depth);
    }
  }
  if (inside)
    return -deepest;
  return convex_minimum([&](double s) { return point_triangle_distance(t, p + s * d); });
}

}  // namespace egoreach::test
