#include "egoreach/core/filter/one_euro_filter.h"

#include <numbers>

#include <glm/geometric.hpp>

namespace egoreach {

namespace {

// Smoothing factor of a first-order low-pass filter of cutoff fc sampled after dt.
float smoothing_factor(float cutoff_hz, float dt_s) {
  const float r = 2.0f * std::numbers::pi_v<float> * cutoff_hz * dt_s;
  return r / (r + 1.0f);
}

}  // namespace

OneEuroFilter::OneEuroFilter(OneEuroParams params) : params_(params) {}

glm::vec3 OneEuroFilter::filter(glm::vec3 x_m, double timestamp_s) {
  if (!has_sample_) {
    x_hat_m_ = x_m;
    x_prev_m_ = x_m;
    dx_hat_m_per_s_ = glm::vec3(0.0f);
    last_timestamp_s_ = timestamp_s;
    has_sample_ = true;
    return x_hat_m_;
  }
  if (!(timestamp_s > last_timestamp_s_)) {
    return x_hat_m_;
  }
  const float dt_s = static_cast<float>(timestamp_s - last_timestamp_s_);
  last_timestamp_s_ = timestamp_s;

  const float alpha_d = smoothing_factor(params_.d_cutoff_hz, dt_s);
  const glm::vec3 dx_m_per_s = (x_m - x_prev_m_) / dt_s;
  x_prev_m_ = x_m;
  dx_hat_m_per_s_ = alpha_d * dx_m_per_s + (1.0f - alpha_d) * dx_hat_m_per_s_;

  const float cutoff_hz = params_.min_cutoff_hz + params_.beta * glm::length(dx_hat_m_per_s_);
  const float alpha = smoothing_factor(cutoff_hz, dt_s);
  x_hat_m_ = alpha * x_m + (1.0f - alpha) * x_hat_m_;
  return x_hat_m_;
}

void OneEuroFilter::reset() {
  has_sample_ = false;
}

}  // namespace egoreach
