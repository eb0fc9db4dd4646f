#pragma once
// Frame pacing of the simulated display: vertical blanks every 1/refresh seconds from an epoch
// on CLOCK_MONOTONIC (XrTime is nanoseconds of that clock). xrWaitFrame gets the next slot
// whose display time lies at least one period ahead, and sleeps until the slot's frame starts
// (one period before its display), so an application renders at most one frame a period and
// its predicted display times strictly increase by whole periods.

#include <openxr/openxr.h>

namespace egoreach::simxr {

// Nanoseconds of CLOCK_MONOTONIC.
XrTime monotonic_now_ns();
// Sleeps until CLOCK_MONOTONIC reaches time_ns (returns at once when it has).
void sleep_until_ns(XrTime time_ns);

struct FrameSlot {
  XrTime wake_ns = 0;     // when the application's frame starts
  XrTime display_ns = 0;  // the predicted display time
};

class FrameTiming {
 public:
  // Precondition: refresh_hz > 0.
  FrameTiming(double refresh_hz, XrTime epoch_ns);
  XrDuration period_ns() const { return period_ns_; }
  // The slot of the next frame for an application asking at now_ns.
  FrameSlot next(XrTime now_ns);

 private:
  XrTime epoch_ns_;
  XrDuration period_ns_;
  XrTime last_display_ns_ = 0;
};

}  // namespace egoreach::simxr
