#include "inside_depth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

namespace egoreach {
namespace {

constexpr double kThicknessShare = 0.8;
constexpr int kGrid = 24;         // samples per edge of the face
constexpr double kInset = 0.001;  // towards the centroid: off the edges the neighbours share

// Where the ray from `origin` along `direction` first crosses triangle (a, b, c), or
// infinity (Moeller-Trumbore, in double).
double ray_hit_m(glm::dvec3 origin, glm::dvec3 direction, glm::dvec3 a, glm::dvec3 b,
                 glm::dvec3 c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-14)
    return INFINITY;
  const glm::dvec3 t = origin - a;
  const double u = glm::dot(t, p) / det;
  const glm::dvec3 q = glm::cross(t, e1);
  const double v = glm::dot(direction, q) / det;
  const double distance = glm::dot(e2, q) / det;
  return (u < 0.0 || v < 0.0 || u + v > 1.0 || distance <= 1e-9) ? INFINITY : distance;
}

}  // namespace

void measure_inside_depths(std::span<const glm::vec3> point_pos_world_m, BodyModel& body) {
  const auto corner = [&](const SurfaceTriangle& t, int k) -> glm::dvec3 {
    return point_pos_world_m[t.points[k]];
  };
  for (SurfaceTriangle& triangle : body.triangles) {
    const glm::dvec3 a = corner(triangle, 0), b = corner(triangle, 1), c = corner(triangle, 2);
    const glm::dvec3 normal = glm::cross(b - a, c - a);
    if (!(glm::length(normal) > 1e-12)) {
      triangle.inside_depth_m = {0.0f, 0.0f, 0.0f};  // no face, no inside
      continue;
    }
    const glm::dvec3 inwards = -glm::normalize(normal);
    const glm::dvec3 centroid = (a + b + c) / 3.0;
    // The depth budget below a point of the face: a share of the thickness there.
    const auto budget = [&](glm::dvec3 weights) {
      const glm::dvec3 origin =
          (1.0 - kInset) * (weights.x * a + weights.y * b + weights.z * c) + kInset * centroid;
      double thickness = INFINITY;
      for (const SurfaceTriangle& other : body.triangles) {
        if (&other != &triangle) {
          thickness = std::min(thickness, ray_hit_m(origin, inwards, corner(other, 0),
                                                    corner(other, 1), corner(other, 2)));
        }
      }
      return std::min(kThicknessShare * thickness, static_cast<double>(kMaxInsideDepthM));
    };
    // Corner depths whose interpolation stays within every sample's budget, as large as
    // a simple filling makes them: the three rise together in small steps, and a corner
    // stops when its next step would take a sample over budget. Along a thin wedge's edge
    // the budget is about 0, so the two corners there stop at once and the third goes on:
    // the depth grows linearly away from the edge, as the wedge does.
    std::vector<std::pair<glm::dvec3, double>> samples;
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; i + j <= kGrid; ++j) {
        const glm::dvec3 weights(1.0 - (i + j) / double(kGrid), i / double(kGrid),
                                 j / double(kGrid));
        samples.emplace_back((1.0 - kInset) * weights + kInset / 3.0, budget(weights));
      }
    }
    constexpr int kSteps = 400;
    const double step_m = kMaxInsideDepthM / kSteps;
    glm::dvec3 depth(0.0);
    std::array<bool, 3> rising = {true, true, true};
    for (int n = 0; n < kSteps; ++n) {
      for (int k = 0; k < 3; ++k) {
        if (!rising[k])
          continue;
        glm::dvec3 next = depth;
        next[k] += step_m;
        const bool fits = std::all_of(samples.begin(), samples.end(), [&](const auto& sample) {
          return glm::dot(sample.first, next) <= sample.second;
        });
        if (fits)
          depth = next;
        else
          rising[k] = false;
      }
    }
    for (int k = 0; k < 3; ++k)
      triangle.inside_depth_m[k] = static_cast<float>(depth[k]);
  }
}

}  // namespace egoreach
