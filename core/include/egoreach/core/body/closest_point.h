#pragma once
// Closest-point queries on the body's surface elements (Ericson, "Real-Time Collision
// Detection", 5.1). All inputs and outputs are in one common frame (world, metres).
// Inline: they run some fifty times per effector and frame. Each query also returns the element's
// local parameters, so the point can be rebuilt on another body: barycentric coordinates on a
// triangle, the axial parameter on a segment.

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace egoreach {

struct TrianglePoint {
  glm::vec3 point_m;
  glm::vec3 barycentric;  // weights of a, b, c; they sum to 1, each in [0, 1]
};

// The parameter t in [0, 1] of the point a + t (b - a) of segment [a, b] nearest to p.
inline float closest_parameter_on_segment(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float length_sq = glm::dot(ab, ab);
  if (length_sq <= 0.0f)
    return 0.0f;
  return std::clamp(glm::dot(p - a, ab) / length_sq, 0.0f, 1.0f);
}

// The point of triangle (a, b, c) nearest to p. Degenerate triangles are handled (the
// result is then on an edge or a vertex).
// Ericson's region test: find the Voronoi region of p (vertex, edge or face) and project.
inline TrianglePoint closest_point_on_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 ab = b - a;
  const glm::vec3 ac = c - a;
  const glm::vec3 ap = p - a;
  const float d1 = glm::dot(ab, ap);
  const float d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f)
    return {a, {1.0f, 0.0f, 0.0f}};

  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp);
  const float d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3)
    return {b, {0.0f, 1.0f, 0.0f}};

  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
    const float v = d1 / (d1 - d3);
    return {a + v * ab, {1.0f - v, v, 0.0f}};
  }

  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp);
  const float d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6)
    return {c, {0.0f, 0.0f, 1.0f}};

  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
    const float w = d2 / (d2 - d6);
    return {a + w * ac, {1.0f - w, 0.0f, w}};
  }

  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), {0.0f, 1.0f - w, w}};
  }

  const float denom = va + vb + vc;
  if (denom <= 0.0f) {  // degenerate (collinear) triangle: fall back to its longest edge
    const float t_ab = closest_parameter_on_segment(p, a, b);
    const float t_ac = closest_parameter_on_segment(p, a, c);
    const glm::vec3 on_ab = a + t_ab * ab;
    const glm::vec3 on_ac = a + t_ac * ac;
    if (glm::dot(p - on_ab, p - on_ab) <= glm::dot(p - on_ac, p - on_ac)) {
      return {on_ab, {1.0f - t_ab, t_ab, 0.0f}};
    }
    return {on_ac, {1.0f - t_ac, 0.0f, t_ac}};
  }
  const float v = vb / denom;
  const float w = vc / denom;
  return {a + ab * v + ac * w, {1.0f - v - w, v, w}};
}

// A triangle prepared once per frame for many queries: its plane's dual basis gives the
// barycentric coordinates of a projection in two dot products, so a point above the face
// (the common case near the body) skips the region tests.
struct PreparedTriangle {
  glm::vec3 a, b, c;
  glm::vec3 ab, ac;
  glm::vec3 dual_b, dual_c;  // dot(dual_b, q - a) is q's weight of b (of c), for q in the plane
  bool degenerate;
};

inline PreparedTriangle prepare_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  PreparedTriangle t{a, b, c, b - a, c - a, glm::vec3(0.0f), glm::vec3(0.0f), true};
  const float d00 = glm::dot(t.ab, t.ab), d01 = glm::dot(t.ab, t.ac), d11 = glm::dot(t.ac, t.ac);
  const float det = d00 * d11 - d01 * d01;
  if (det > 1e-12f * d00 * d11) {
    const float inv = 1.0f / det;
    t.dual_b = (d11 * t.ab - d01 * t.ac) * inv;
    t.dual_c = (d00 * t.ac - d01 * t.ab) * inv;
    t.degenerate = false;
  }
  return t;
}

inline TrianglePoint closest_point_on_triangle(glm::vec3 p, const PreparedTriangle& t) {
  if (!t.degenerate) {
    const glm::vec3 ap = p - t.a;
    const float v = glm::dot(t.dual_b, ap);
    const float w = glm::dot(t.dual_c, ap);
    if (v >= 0.0f && w >= 0.0f && v + w <= 1.0f)
      return {t.a + v * t.ab + w * t.ac, {1.0f - v - w, v, w}};
  }
  return closest_point_on_triangle(p, t.a, t.b, t.c);
}

}  // namespace egoreach
