#pragma once
// The desktop view's clock: frames at a steady rate (60 Hz, a monitor's), on the wall clock
// from the session's start; a frame late by more than one interval is not made up for (the
// next one comes at once). No frame comes once the window is closed.

#include <chrono>

#include "desktop/desktop_window.h"
#include "framework/frame_clock.h"

namespace egoreach::desktop {

class DesktopClock final : public games::FrameClock {
 public:
  // `window` must outlive the clock. Precondition: rate_hz > 0.
  explicit DesktopClock(const DesktopWindow& window, double rate_hz = 60.0);
  Result<double> next_frame_s() override;

 private:
  const DesktopWindow& window_;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point start_{};
  std::chrono::steady_clock::time_point next_{};
  bool started_ = false;
};

}  // namespace egoreach::desktop
