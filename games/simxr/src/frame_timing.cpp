#include "frame_timing.h"

#include <cassert>
#include <cerrno>
#include <cmath>
#include <ctime>

namespace egoreach::simxr {

XrTime monotonic_now_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return XrTime{now.tv_sec} * 1'000'000'000 + now.tv_nsec;
}

void sleep_until_ns(XrTime time_ns) {
  timespec until{};
  until.tv_sec = static_cast<time_t>(time_ns / 1'000'000'000);
  until.tv_nsec = static_cast<long>(time_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
  }
}

FrameTiming::FrameTiming(double refresh_hz, XrTime epoch_ns)
    : epoch_ns_(epoch_ns), period_ns_(static_cast<XrDuration>(std::llround(1e9 / refresh_hz))) {
  assert(refresh_hz > 0.0);
}

FrameSlot FrameTiming::next(XrTime now_ns) {
  // The first vertical blank at or after now starts the frame; it is shown at the next one.
  const XrTime since = now_ns > epoch_ns_ ? now_ns - epoch_ns_ : 0;
  const XrTime blank = epoch_ns_ + (since + period_ns_ - 1) / period_ns_ * period_ns_;
  XrTime display = blank + period_ns_;
  if (display <= last_display_ns_)
    display = last_display_ns_ + period_ns_;
  last_display_ns_ = display;
  return FrameSlot{display - period_ns_, display};
}

}  // namespace egoreach::simxr
