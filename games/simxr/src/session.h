#pragma once
// The session state machine (specification section 9.3): IDLE -> READY at creation;
// xrBeginSession -> SYNCHRONIZED at the first xrWaitFrame -> VISIBLE and FOCUSED at the first
// submitted frame (at once for a headless session); an exit (xrRequestExitSession, or the
// runtime's own after EGOREACH_SIMXR_FRAMES frames) steps down FOCUSED -> VISIBLE ->
// SYNCHRONIZED -> STOPPING; xrEndSession -> IDLE -> EXITING. The failure switch
// (EGOREACH_SIMXR_FAIL_AFTER_FRAMES) loses the session: LOSS_PENDING is queued and every
// call on it but xrDestroySession returns XR_ERROR_SESSION_LOST.

#include <cstdint>

#include <openxr/openxr.h>

#include "runtime.h"

namespace egoreach::simxr {

// The live session of `handle`, or an error code (XR_ERROR_HANDLE_INVALID, and
// XR_ERROR_SESSION_LOST when `allow_lost` is false), with a message naming `function`.
XrResult find_session(const char* function, XrSession handle, Session** session,
                      bool allow_lost = false);

// Counts a frame (a submitted one, or a headless loop iteration) and applies the exit and
// failure switches.
void count_frame(std::uint64_t handle, Session& session);
// Steps the running session down to STOPPING (an exit).
void begin_stopping(std::uint64_t handle, Session& session);

// Now on the session's clock: CLOCK_MONOTONIC, or with EGOREACH_SIMXR_PACING=free (a virtual
// clock) the display time of the frame under way.
XrTime runtime_now_ns(const Session& session);

// The session clock in seconds from an XrTime.
inline double session_seconds(const Session& session, XrTime time) {
  return static_cast<double>(time - session.epoch_ns) * 1e-9;
}

}  // namespace egoreach::simxr
