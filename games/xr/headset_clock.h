#pragma once
// The session's clock in the headset: each frame's time is the runtime's predicted display
// time for it (xrWaitFrame), in seconds from the first frame, so what the game computes is
// shown when it is true. No frame comes once the runtime ended or lost the session.

#include "framework/frame_clock.h"
#include "xr/headset_session.h"

namespace egoreach::xr {

class HeadsetClock final : public games::FrameClock {
 public:
  explicit HeadsetClock(HeadsetSession& session) : session_(session) {}
  Result<double> next_frame_s() override { return session_.begin_frame(); }

 private:
  HeadsetSession& session_;
};

}  // namespace egoreach::xr
