#include "desktop/body_ray.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace egoreach::desktop {
namespace {

// The nearest t >= 0 at which the ray meets the sphere, when it does.
std::optional<float> ray_sphere(glm::vec3 origin, glm::vec3 dir, glm::vec3 centre, float r) {
  const glm::vec3 m = origin - centre;
  const float b = glm::dot(m, dir);
  const float c = glm::dot(m, m) - r * r;
  if (c <= 0.0f)
    return 0.0f;  // inside
  if (b > 0.0f)
    return std::nullopt;  // outside and pointing away
  const float disc = b * b - c;
  if (disc < 0.0f)
    return std::nullopt;
  return -b - std::sqrt(disc);
}

// Moeller-Trumbore, either face; t >= 0.
std::optional<float> ray_triangle(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b,
                                  glm::vec3 c) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 p = glm::cross(dir, e2);
  const float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12f)
    return std::nullopt;
  const float inv = 1.0f / det;
  const glm::vec3 s = origin - a;
  const float u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f)
    return std::nullopt;
  const glm::vec3 q = glm::cross(s, e1);
  const float v = glm::dot(dir, q) * inv;
  if (v < 0.0f || u + v > 1.0f)
    return std::nullopt;
  const float t = glm::dot(e2, q) * inv;
  if (t < 0.0f)
    return std::nullopt;
  return t;
}

}  // namespace

std::optional<float> ray_capsule(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b,
                                 float r) {
  std::optional<float> best;
  const auto keep = [&](std::optional<float> t) {
    if (t && (!best || *t < *best))
      best = t;
  };
  keep(ray_sphere(origin, dir, a, r));
  keep(ray_sphere(origin, dir, b, r));
  const glm::vec3 axis = b - a;
  const float length = glm::length(axis);
  if (length < 1e-7f)
    return best;
  const glm::vec3 u = axis / length;
  // The cylinder's side: |(m + t d) x u| = r, with m = origin - a.
  const glm::vec3 m = origin - a;
  const glm::vec3 d_perp = dir - glm::dot(dir, u) * u;
  const glm::vec3 m_perp = m - glm::dot(m, u) * u;
  const float qa = glm::dot(d_perp, d_perp);
  const float qb = glm::dot(m_perp, d_perp);
  const float qc = glm::dot(m_perp, m_perp) - r * r;
  const auto on_side = [&](float t) {
    const float along = glm::dot(m + t * dir, u);
    return along >= 0.0f && along <= length;
  };
  if (qc <= 0.0f && on_side(0.0f))
    return 0.0f;  // inside the cylinder
  if (qa > 1e-12f) {
    const float disc = qb * qb - qa * qc;
    if (disc >= 0.0f) {
      const float t = (-qb - std::sqrt(disc)) / qa;
      if (t >= 0.0f && on_side(t))
        keep(t);
    }
  }
  return best;
}

std::optional<SurfaceHit> ray_hit_body(const BodyModel& body, const BodyState& state,
                                       std::span<const int> elements, const render::Ray& ray) {
  std::optional<SurfaceHit> best;
  const glm::vec3 o = ray.origin_world_m, d = ray.direction_world;
  for (const int element : elements) {
    std::optional<float> t;
    glm::vec3 normal(0.0f);
    if (body.is_triangle(element)) {
      const SurfaceTriangle& tri = body.triangles[static_cast<std::size_t>(element)];
      const glm::vec3 a = state.point_pos_world_m[static_cast<std::size_t>(tri.points[0])];
      const glm::vec3 b = state.point_pos_world_m[static_cast<std::size_t>(tri.points[1])];
      const glm::vec3 c = state.point_pos_world_m[static_cast<std::size_t>(tri.points[2])];
      t = ray_triangle(o, d, a, b, c);
      normal = glm::normalize(glm::cross(b - a, c - a));  // outward by the mesh's winding
    } else {
      const auto c = static_cast<std::size_t>(element) - body.triangles.size();
      const glm::vec3 a = state.capsule_start_world_m[c], b = state.capsule_end_world_m[c];
      t = ray_capsule(o, d, a, b, body.capsules[c].radius_m);
      if (t) {
        const glm::vec3 p = o + *t * d;
        const glm::vec3 axis = b - a;
        const float len2 = glm::dot(axis, axis);
        const float s = len2 > 0.0f ? glm::clamp(glm::dot(p - a, axis) / len2, 0.0f, 1.0f) : 0.0f;
        const glm::vec3 out = p - (a + s * axis);
        normal = glm::length(out) > 1e-6f ? glm::normalize(out) : -d;
      }
    }
    if (t && (!best || *t < best->distance_m)) {
      best = SurfaceHit{o + *t * d, normal, *t, element};
    }
  }
  return best;
}

}  // namespace egoreach::desktop
