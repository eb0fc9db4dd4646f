#include "egoreach/core/filter/tracking_loss_fade.h"

#include <algorithm>
#include <cassert>

namespace egoreach {

TrackingLossFade::TrackingLossFade(double fade_out_s, double fade_in_s)
    : fade_out_s_(fade_out_s), fade_in_s_(fade_in_s) {
  assert(fade_out_s >= 0.0 && fade_in_s >= 0.0);
}

float TrackingLossFade::update(bool tracked, double timestamp_s) {
  if (!has_sample_) {
    progress_ = tracked ? 1.0 : 0.0;
    last_timestamp_s_ = timestamp_s;
    has_sample_ = true;
    return weight();
  }
  if (!(timestamp_s > last_timestamp_s_)) {
    return weight();
  }
  const double dt_s = timestamp_s - last_timestamp_s_;
  last_timestamp_s_ = timestamp_s;
  if (tracked) {
    progress_ = fade_in_s_ > 0.0 ? std::min(1.0, progress_ + dt_s / fade_in_s_) : 1.0;
  } else {
    progress_ = fade_out_s_ > 0.0 ? std::max(0.0, progress_ - dt_s / fade_out_s_) : 0.0;
  }
  return weight();
}

float TrackingLossFade::weight() const {
  return static_cast<float>(progress_ * progress_ * (3.0 - 2.0 * progress_));
}

void TrackingLossFade::reset() {
  has_sample_ = false;
  progress_ = 1.0;
}

}  // namespace egoreach
