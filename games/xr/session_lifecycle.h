#pragma once
// The OpenXR session's life as states, as the specification's session state diagram has
// it (and hello_xr handles it): what the application must do on each state the runtime
// announces, whether frames may run, whether input reaches the application, and why the
// session can go no further. Pure: the calls themselves are HeadsetSession's.
//
//   IDLE -> READY: begin the session          STOPPING: end the session
//   SYNCHRONIZED / VISIBLE / FOCUSED: frames   EXITING, LOSS_PENDING, instance loss: stop
//
// A stop the application asked for (xrRequestExitSession after the last trial) is an exit;
// any other is an interruption, with a reason a therapist can read.

#include <string>

#include <openxr/openxr.h>

namespace egoreach::xr {

enum class LifecycleAction { kNone, kBeginSession, kEndSession, kStop };

class SessionLifecycle {
 public:
  // A XrEventDataSessionStateChanged; returns what the application must do now.
  LifecycleAction on_state(XrSessionState state);
  // XrEventDataInstanceLossPending.
  LifecycleAction on_instance_loss();
  // A call returned XR_ERROR_SESSION_LOST (or another error the session cannot survive).
  LifecycleAction on_failure(const std::string& what);
  void on_begun() { running_ = true; }
  void on_ended() { running_ = false; }
  // The application asks to end the session (the game is over).
  void on_exit_requested() { exit_requested_ = true; }

  XrSessionState state() const { return state_; }
  // Between xrBeginSession and xrEndSession: the frame loop runs.
  bool running() const { return running_; }
  // The runtime routes input to the application.
  bool focused() const { return state_ == XR_SESSION_STATE_FOCUSED; }
  bool stopped() const { return stopped_; }
  // Stopped, and not because the application asked for it.
  bool interrupted() const { return stopped_ && !exit_requested_; }
  const std::string& stop_reason() const { return stop_reason_; }

 private:
  LifecycleAction stop(std::string reason);

  XrSessionState state_ = XR_SESSION_STATE_UNKNOWN;
  bool running_ = false;
  bool exit_requested_ = false;
  bool stopped_ = false;
  std::string stop_reason_;
};

const char* session_state_name(XrSessionState state);

}  // namespace egoreach::xr
