#pragma once
// Closest-point queries on the body's surface elements (Ericson, "Real-Time Collision
// Detection", 5.1). All inputs and outputs are in one common frame (world, metres).
// Inline: the encoding refines near elements with them every frame. Each query also returns the
// element's local parameters, so the point can be rebuilt on another body: barycentric coordinates
// on a triangle, the axial parameter on a segment.

#include <algorithm>
#include <cmath>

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
  const glm::vec3 n = glm::cross(ab, ac);
  if (glm::dot(n, n) <= 1e-12f * glm::dot(ab, ab) * glm::dot(ac, ac) || glm::dot(ab, ab) == 0.0f ||
      glm::dot(ac, ac) == 0.0f) {
    // Degenerate (collinear or repeated vertices): the nearest of the three edges.
    TrianglePoint best{a, {1.0f, 0.0f, 0.0f}};
    float best_d2 = INFINITY;
    const auto edge = [&](glm::vec3 from, glm::vec3 to, int i, int j) {
      const float t = closest_parameter_on_segment(p, from, to);
      const glm::vec3 q = from + t * (to - from);
      const float d2 = glm::dot(p - q, p - q);
      if (d2 < best_d2) {
        best_d2 = d2;
        best.point_m = q;
        best.barycentric = glm::vec3(0.0f);
        best.barycentric[i] = 1.0f - t;
        best.barycentric[j] += t;
      }
    };
    edge(a, b, 0, 1);
    edge(a, c, 0, 2);
    edge(b, c, 1, 2);
    return best;
  }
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
  const float v = vb / denom;
  const float w = vc / denom;
  return {a + ab * v + ac * w, {1.0f - v - w, v, w}};
}

}  // namespace egoreach
