#pragma once
// The shortest-arc rotation taking one unit direction onto another (private to core/ik).

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace egoreach::detail {

// A unit vector perpendicular to the unit vector `v`.
inline glm::vec3 any_perpendicular(glm::vec3 v) {
  // Cross with the world axis least aligned with v, so the result is well conditioned.
  const glm::vec3 a = glm::abs(v);
  const glm::vec3 axis = a.x <= a.y && a.x <= a.z ? glm::vec3(1.0f, 0.0f, 0.0f)
                         : a.y <= a.z             ? glm::vec3(0.0f, 1.0f, 0.0f)
                                                  : glm::vec3(0.0f, 0.0f, 1.0f);
  return glm::normalize(glm::cross(v, axis));
}

// The rotation of least angle with q * from = to, both unit. Opposite directions have no
// unique shortest arc: a half turn about any perpendicular axis is returned.
// Computed in double: 1 + cos loses every digit in float when the arc nears a half turn,
// which a limb folding back onto itself does.
inline glm::quat minimal_rotation(glm::vec3 from, glm::vec3 to) {
  const glm::dvec3 f(from);
  const glm::dvec3 t(to);
  const double one_plus_cos = 1.0 + glm::dot(f, t);
  if (one_plus_cos < 1e-12) {
    const glm::vec3 axis = any_perpendicular(from);
    return glm::quat(0.0f, axis.x, axis.y, axis.z);
  }
  // (1 + cos, from x to), normalised, is the half-angle quaternion of the arc.
  const glm::dquat q = glm::normalize(glm::dquat(one_plus_cos, glm::cross(f, t)));
  return glm::quat(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y),
                   static_cast<float>(q.z));
}

}  // namespace egoreach::detail
