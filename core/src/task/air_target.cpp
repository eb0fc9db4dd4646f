#include "egoreach/core/task/air_target.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

namespace egoreach::task {

Result<glm::vec3> air_target_position(glm::vec3 t1_m, glm::vec3 t3_m, float distance_m,
                                      glm::vec3 up) {
  if (!(distance_m > 0.0f))
    return make_error("air target: the reach distance must be positive");
  const glm::vec3 axis = t3_m - t1_m;
  const float separation_m = glm::length(axis);
  if (separation_m < 1e-6f)
    return make_error("air target: T1 and T3 are at the same place");
  const float half = 0.5f * separation_m;
  if (half > distance_m) {
    return make_error("air target: T1 and T3 are " + std::to_string(separation_m) +
                      " m apart, more than twice the reach distance " + std::to_string(distance_m) +
                      " m: the spheres do not intersect (check the body calibration and arm "
                      "length)");
  }
  const glm::vec3 n = axis / separation_m;
  const glm::vec3 up_in_plane = up - glm::dot(up, n) * n;
  const float up_length = glm::length(up_in_plane);
  if (!(glm::length(up) > 0.0f) || !(up_length > 1e-6f * glm::length(up)))
    return make_error("air target: 'up' is along T1 -> T3, the circle has no single top");
  const float radius_m = std::sqrt(distance_m * distance_m - half * half);
  return 0.5f * (t1_m + t3_m) + radius_m * (up_in_plane / up_length);
}

}  // namespace egoreach::task
