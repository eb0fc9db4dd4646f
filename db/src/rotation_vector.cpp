#include "rotation_vector.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace egoreach::db::detail {

glm::dvec3 rotation_vector(const glm::dquat& q_in) {
  const glm::dquat q = q_in.w < 0.0 ? -q_in : q_in;
  const glm::dvec3 axis(q.x, q.y, q.z);
  const double s = glm::length(axis);
  if (s < 1e-300)
    return glm::dvec3(0.0);
  // atan2 keeps full precision at small and large angles alike (acos(w) would not).
  const double angle = 2.0 * std::atan2(s, q.w);
  return axis * (angle / s);
}

glm::dvec3 rotation_vector_near(const glm::dquat& q, const glm::dvec3& near) {
  const glm::dvec3 v = rotation_vector(q);
  const double angle = glm::length(v);
  if (angle < 1e-12)
    return v;
  const glm::dvec3 other = v * (1.0 - 2.0 * std::numbers::pi / angle);
  return glm::dot(other - near, other - near) < glm::dot(v - near, v - near) ? other : v;
}

glm::dquat rotation_from_vector(const glm::dvec3& v) {
  const double angle = glm::length(v);
  const double half = 0.5 * angle;
  // sin(a/2)/a, by its series below 1e-4 rad where the quotient loses digits.
  const double k = angle < 1e-4 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
  return glm::dquat(std::cos(half), v.x * k, v.y * k, v.z * k);
}

}  // namespace egoreach::db::detail
