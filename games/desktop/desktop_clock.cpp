#include "desktop/desktop_clock.h"

#include <thread>

namespace egoreach::desktop {

DesktopClock::DesktopClock(const DesktopWindow& window, double rate_hz)
    : window_(window),
      interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(1.0 / rate_hz))) {}

Result<double> DesktopClock::next_frame_s() {
  if (window_.closed())
    return make_error("the desktop window was closed");
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    start_ = next_ = now;
  } else if (now < next_) {
    std::this_thread::sleep_until(next_);
  } else if (now - next_ > interval_) {
    next_ = now;  // late: carry on from now rather than rush to catch up
  }
  const double time_s = std::chrono::duration<double>(next_ - start_).count();
  next_ += interval_;
  return time_s;
}

}  // namespace egoreach::desktop
