#include "egoreach/core/task/dwell_timer.h"

namespace egoreach::task {

bool DwellTimer::update(bool condition, double time_s) {
  if (done_at_s_)
    return true;
  if (!condition) {
    held_since_s_.reset();
    return false;
  }
  if (!held_since_s_)
    held_since_s_ = time_s;
  if (time_s - *held_since_s_ >= required_s_)
    done_at_s_ = time_s;
  return done_at_s_.has_value();
}

void DwellTimer::reset() {
  held_since_s_.reset();
  done_at_s_.reset();
}

void DwellTimer::reset(double required_s) {
  required_s_ = required_s;
  reset();
}

}  // namespace egoreach::task
