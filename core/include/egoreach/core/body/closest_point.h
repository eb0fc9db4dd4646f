#pragma once
// Closest-point queries on the body's surface elements (Ericson, "Real-Time Collision
// Detection", 5.1). All inputs and outputs are in one common frame (world, metres).
// Each query also returns the element's local parameters, so the point can be rebuilt
// on another body: barycentric coordinates on a triangle, the axial parameter on a segment.

#include <glm/vec3.hpp>

namespace egoreach {

struct TrianglePoint {
  glm::vec3 point_m;
  glm::vec3 barycentric;  // weights of a, b, c; they sum to 1, each in [0, 1]
};

// The point of triangle (a, b, c) nearest to p. Degenerate triangles are handled (the
// result is then on an edge or a vertex).
TrianglePoint closest_point_on_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c);

// The parameter t in [0, 1] of the point a + t (b - a) of segment [a, b] nearest to p.
float closest_parameter_on_segment(glm::vec3 p, glm::vec3 a, glm::vec3 b);

}  // namespace egoreach
