#include "egoreach/core/filter/speed_limiter.h"

#include <cassert>

#include <glm/geometric.hpp>

namespace egoreach {

SpeedLimiter::SpeedLimiter(float max_speed_m_per_s) : max_speed_m_per_s_(max_speed_m_per_s) {
  assert(max_speed_m_per_s > 0.0f);
}

glm::vec3 SpeedLimiter::limit(glm::vec3 pos_m, double timestamp_s) {
  if (!has_sample_) {
    last_output_m_ = pos_m;
    last_timestamp_s_ = timestamp_s;
    has_sample_ = true;
    return last_output_m_;
  }
  if (!(timestamp_s > last_timestamp_s_)) {
    return last_output_m_;
  }
  const double dt_s = timestamp_s - last_timestamp_s_;
  last_timestamp_s_ = timestamp_s;
  const glm::vec3 step_m = pos_m - last_output_m_;
  const float step_length_m = glm::length(step_m);
  const float max_step_m = static_cast<float>(static_cast<double>(max_speed_m_per_s_) * dt_s);
  if (step_length_m <= max_step_m) {
    last_output_m_ = pos_m;
  } else {
    last_output_m_ += step_m * (max_step_m / step_length_m);
  }
  return last_output_m_;
}

void SpeedLimiter::reset() {
  has_sample_ = false;
}

}  // namespace egoreach
