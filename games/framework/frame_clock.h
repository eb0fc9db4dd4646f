#pragma once
// The session's clock, injected: the session runner reads time only from here (never the
// wall clock), so a headless session is reproducible and a test can drive time. A headset
// supplies its runtime's predicted display times (games/xr), the desktop window its own
// paced frames; headless sessions step at a fixed tracking rate. Seconds, monotonic, from
// the session's start.

#include "egoreach/core/result.h"

namespace egoreach::games {

class FrameClock {
 public:
  virtual ~FrameClock() = default;
  // The time of the next frame (strictly increasing), or why no frame will come: the
  // headset's runtime ended or lost the session, the window was closed. The session then
  // stops where it is, its finished trials kept.
  virtual Result<double> next_frame_s() = 0;
};

// Frames at a fixed rate: 0, 1/rate, 2/rate, ... Precondition: rate_hz > 0.
class FixedStepClock final : public FrameClock {
 public:
  explicit FixedStepClock(double rate_hz = 90.0) : interval_s_(1.0 / rate_hz) {}
  Result<double> next_frame_s() override { return static_cast<double>(frame_++) * interval_s_; }
  double interval_s() const { return interval_s_; }

 private:
  double interval_s_;
  long long frame_ = 0;
};

}  // namespace egoreach::games
