#include "runtime.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <openxr/openxr_reflection.h>

#include "api.h"
#include "swapchain.h"

namespace egoreach::simxr {

Runtime& runtime() {
  static Runtime state;
  return state;
}

std::uint64_t next_handle() {
  // Starts from the clock, so that handles of a runtime loaded again after xrDestroyInstance
  // (the loader unloads it) do not repeat earlier ones.
  static std::atomic<std::uint64_t> next{
      (static_cast<std::uint64_t>(monotonic_now_ns()) & 0xffffffffu) << 16 | 1};
  return next.fetch_add(1);
}

std::string result_name(XrResult result) {
  switch (result) {
#define SIMXR_RESULT_NAME(name, value) \
  case name:                           \
    return #name;
    XR_LIST_ENUM_XrResult(SIMXR_RESULT_NAME)
#undef SIMXR_RESULT_NAME
        default : break;
  }
  return (result >= 0 ? "XR_UNKNOWN_SUCCESS_" : "XR_UNKNOWN_FAILURE_") + std::to_string(result);
}

XrResult fail(XrResult code, const char* function, const std::string& why) {
  static const bool quiet = std::getenv("EGOREACH_SIMXR_QUIET") != nullptr;
  if (!quiet)
    std::fprintf(stderr, "egoreach-simxr: %s: %s (%s)\n", function, why.c_str(),
                 result_name(code).c_str());
  return code;
}

Instance* find_instance(XrInstance handle) {
  Runtime& rt = runtime();
  return rt.instance != nullptr && rt.instance_handle == raw(handle) ? rt.instance.get() : nullptr;
}

void queue_event(const XrEventDataBuffer& event) {
  Runtime& rt = runtime();
  if (rt.instance != nullptr)
    rt.instance->events.push_back(event);
}

void queue_session_state(std::uint64_t session_handle, Session& session, XrSessionState state) {
  XrEventDataBuffer buffer{};
  auto& changed = *reinterpret_cast<XrEventDataSessionStateChanged*>(&buffer);
  changed.type = XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED;
  changed.next = nullptr;
  changed.session = as_handle<XrSession>(session_handle);
  changed.state = state;
  changed.time = monotonic_now_ns();
  session.queued_state = state;
  queue_event(buffer);
}

void destroy_session_objects(std::uint64_t session_handle) {
  Runtime& rt = runtime();
  Session* session = rt.sessions.find(session_handle);
  if (session == nullptr)
    return;
  rt.spaces.erase_if([&](const Space& space) { return space.session == session_handle; });
  rt.hand_trackers.erase_if(
      [&](const HandTracker& tracker) { return tracker.session == session_handle; });
  rt.swapchains.erase_if([&](Swapchain& swapchain) {
    if (swapchain.session != session_handle)
      return false;
    delete_textures(*session, swapchain);
    return true;
  });
  for (const std::uint64_t set_handle : session->attached_sets)
    if (ActionSet* set = rt.action_sets.find(set_handle))
      std::erase(set->attached_to, session_handle);
  // Events of the session stay out of the queue once it is gone.
  if (rt.instance != nullptr)
    std::erase_if(rt.instance->events, [&](const XrEventDataBuffer& event) {
      return event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED &&
             raw(reinterpret_cast<const XrEventDataSessionStateChanged&>(event).session) ==
                 session_handle;
    });
  rt.sessions.erase(session_handle);
}

XrPosef to_xr(const RigidTransform& t) {
  XrPosef pose;
  pose.orientation = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
  pose.position = {t.translation_m.x, t.translation_m.y, t.translation_m.z};
  return pose;
}

RigidTransform from_xr(const XrPosef& pose) {
  RigidTransform t;
  t.rotation = glm::normalize(
      glm::quat(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z));
  t.translation_m = {pose.position.x, pose.position.y, pose.position.z};
  return t;
}

bool is_valid_pose(const XrPosef& pose) {
  const float values[] = {pose.orientation.x, pose.orientation.y, pose.orientation.z,
                          pose.orientation.w, pose.position.x,    pose.position.y,
                          pose.position.z};
  for (const float v : values)
    if (!std::isfinite(v))
      return false;
  const float norm =
      std::sqrt(pose.orientation.x * pose.orientation.x + pose.orientation.y * pose.orientation.y +
                pose.orientation.z * pose.orientation.z + pose.orientation.w * pose.orientation.w);
  return std::fabs(norm - 1.0f) <= 0.01f;
}

}  // namespace egoreach::simxr
