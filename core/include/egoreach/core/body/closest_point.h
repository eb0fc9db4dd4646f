#pragma once
// Closest points between segments, in closed form (Ericson, "Real-Time Collision
// Detection", 5.1.2 and 5.1.9). All inputs and outputs are in one common frame (world,
// metres). Inline and written with selects only, so that the body's vectorised loops
// (TriangleBatch, CapsuleBatch) take them in; also usable one pair at a time.

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace egoreach {

// The parameter t in [0, 1] of the point a + t (b - a) of segment [a, b] nearest to p.
inline float closest_parameter_on_segment(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float length_sq = glm::dot(ab, ab);
  if (length_sq <= 0.0f)
    return 0.0f;
  return std::clamp(glm::dot(p - a, ab) / length_sq, 0.0f, 1.0f);
}

// The nearest pair of the segments p + s d and q + t e, s and t in [0, 1]: the points
// p + s d and q + t e, and the squared distance between them.
struct SegmentPair {
  float s;
  float t;
  float distance_sq;
};

// The first segment comes with 1 / (d . d) (0 for a zero-length segment) and the second with
// e . e and 1 / (e . e) (likewise), which a batch computes once. Either segment may be a
// point; parallel segments give one of their nearest pairs. Exact up to rounding: the pair
// minimises the distance over both parameters, with no iteration. The lines' nearest pair
// divides by |d x e|^2, computed as a cross product rather than (d.d)(e.e) - (d.e)^2, so
// that nearly parallel segments (a hand along a limb) keep their precision in floats.
inline SegmentPair closest_pair_of_segments(glm::vec3 p, glm::vec3 d, float inverse_dd, glm::vec3 q,
                                            glm::vec3 e, float ee, float inverse_ee) {
  const glm::vec3 r = p - q;
  const float de = glm::dot(d, e);
  const float dr = glm::dot(d, r);
  const float er = glm::dot(e, r);
  // The unclamped minimum over s, clamped; parallel (or degenerate) lines: s = 0.
  const glm::vec3 normal = glm::cross(d, e);
  const float normal_sq = glm::dot(normal, normal);
  // |d x e|^2 > 1e-10 (d.d)(e.e), with (d.d) = 1 / inverse_dd.
  const bool skew = normal_sq * inverse_dd > 1e-10f * ee;
  const float s_free = std::min(std::max((de * er - dr * ee) / normal_sq, 0.0f), 1.0f);
  float s = skew ? s_free : 0.0f;
  // The t nearest to that point; when it leaves [0, 1], the s nearest to the clamped end.
  // A point-like second segment (e = 0) goes to the t < 0 case: t = 0.
  const float t_free = inverse_ee > 0.0f ? (de * s + er) * inverse_ee : -1.0f;
  const float s_at_start = std::min(std::max(-dr * inverse_dd, 0.0f), 1.0f);
  const float s_at_end = std::min(std::max((de - dr) * inverse_dd, 0.0f), 1.0f);
  s = t_free < 0.0f ? s_at_start : (t_free > 1.0f ? s_at_end : s);
  const float t = std::min(std::max(t_free, 0.0f), 1.0f);
  const glm::vec3 between = r + s * d - t * e;
  return {s, t, glm::dot(between, between)};
}

}  // namespace egoreach
