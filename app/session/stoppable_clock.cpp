#include "session/stoppable_clock.h"

namespace egoreach::session {

Result<double> StoppableClock::next_frame_s() {
  if (stop_ != nullptr && stop_->load(std::memory_order_relaxed)) {
    stopped_ = true;
    return make_error(kStoppedOnRequest);
  }
  return clock_.next_frame_s();
}

}  // namespace egoreach::session
