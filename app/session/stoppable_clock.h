#pragma once
// The mode's clock, ended by a stop request (SIGTERM or SIGINT in egoreach-play, the
// dashboard's stop button): the first frame asked for after the request is refused, so the
// session runner stops where it is. The trial under way is dropped (a trial cut short has
// no meaningful metrics), the committed ones are kept. Seconds, as the wrapped clock's.

#include <atomic>

#include "framework/frame_clock.h"

namespace egoreach::session {

inline constexpr const char* kStoppedOnRequest = "stopped on request";

class StoppableClock final : public games::FrameClock {
 public:
  // `stop` may be null (never stopped); both must outlive the clock.
  StoppableClock(games::FrameClock& clock, const std::atomic<bool>* stop)
      : clock_(clock), stop_(stop) {}
  Result<double> next_frame_s() override;
  // True once a frame was refused because of the request.
  bool stopped() const { return stopped_; }

 private:
  games::FrameClock& clock_;
  const std::atomic<bool>* stop_;
  bool stopped_ = false;
};

}  // namespace egoreach::session
