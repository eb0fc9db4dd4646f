#include "xr/session_lifecycle.h"

namespace egoreach::xr {

LifecycleAction SessionLifecycle::stop(std::string reason) {
  if (!stopped_) {
    stopped_ = true;
    stop_reason_ = std::move(reason);
  }
  return LifecycleAction::kStop;
}

LifecycleAction SessionLifecycle::on_state(XrSessionState state) {
  state_ = state;
  switch (state) {
    case XR_SESSION_STATE_READY:
      return running_ || stopped_ ? LifecycleAction::kNone : LifecycleAction::kBeginSession;
    case XR_SESSION_STATE_STOPPING:
      return running_ ? LifecycleAction::kEndSession : LifecycleAction::kNone;
    case XR_SESSION_STATE_EXITING:
      return stop(exit_requested_ ? "the session ended"
                                  : "the OpenXR runtime ended the session (the headset's menu "
                                    "quit the application, or the runtime is shutting down)");
    case XR_SESSION_STATE_LOSS_PENDING:
      return stop(
          "the OpenXR runtime lost the session (the headset was disconnected or the runtime "
          "failed)");
    default:
      return LifecycleAction::kNone;
  }
}

LifecycleAction SessionLifecycle::on_instance_loss() {
  return stop("the OpenXR runtime is going away (instance loss pending)");
}

LifecycleAction SessionLifecycle::on_failure(const std::string& what) {
  return stop(what);
}

const char* session_state_name(XrSessionState state) {
  switch (state) {
    case XR_SESSION_STATE_IDLE:
      return "idle";
    case XR_SESSION_STATE_READY:
      return "ready";
    case XR_SESSION_STATE_SYNCHRONIZED:
      return "synchronized";
    case XR_SESSION_STATE_VISIBLE:
      return "visible";
    case XR_SESSION_STATE_FOCUSED:
      return "focused";
    case XR_SESSION_STATE_STOPPING:
      return "stopping";
    case XR_SESSION_STATE_LOSS_PENDING:
      return "loss pending";
    case XR_SESSION_STATE_EXITING:
      return "exiting";
    default:
      return "unknown";
  }
}

}  // namespace egoreach::xr
