#include "session.h"

#include "api.h"
#include "entry_points.h"
#include "spaces.h"
#include "system.h"

namespace egoreach::simxr {

XrResult find_session(const char* function, XrSession handle, Session** session, bool allow_lost) {
  Session* found = runtime().sessions.find(raw(handle));
  if (found == nullptr)
    return fail(XR_ERROR_HANDLE_INVALID, function, "unknown session");
  if (found->lost && !allow_lost)
    return fail(XR_ERROR_SESSION_LOST, function, "the session was lost");
  *session = found;
  return XR_SUCCESS;
}

void begin_stopping(std::uint64_t handle, Session& session) {
  session.exit_requested = true;
  switch (session.queued_state) {
    case XR_SESSION_STATE_FOCUSED:
      queue_session_state(handle, session, XR_SESSION_STATE_VISIBLE);
      [[fallthrough]];
    case XR_SESSION_STATE_VISIBLE:
      queue_session_state(handle, session, XR_SESSION_STATE_SYNCHRONIZED);
      [[fallthrough]];
    case XR_SESSION_STATE_SYNCHRONIZED:
      queue_session_state(handle, session, XR_SESSION_STATE_STOPPING);
      break;
    case XR_SESSION_STATE_READY:
      queue_session_state(handle, session, XR_SESSION_STATE_SYNCHRONIZED);
      queue_session_state(handle, session, XR_SESSION_STATE_STOPPING);
      break;
    default:
      break;  // already stopping
  }
}

XrTime runtime_now_ns(const Session& session) {
  if (runtime().instance->settings.free_pacing && session.last_predicted_ns > 0)
    return session.last_predicted_ns;
  return monotonic_now_ns();
}

void count_frame(std::uint64_t handle, Session& session) {
  const Settings& settings = runtime().instance->settings;
  const std::int64_t frames = session.frames_submitted;
  if (settings.lose_after_frames && frames >= *settings.lose_after_frames && !session.lost) {
    session.lost = true;
    queue_session_state(handle, session, XR_SESSION_STATE_LOSS_PENDING);
    std::fprintf(stderr,
                 "egoreach-simxr: the session is lost after %lld frames "
                 "(EGOREACH_SIMXR_FAIL_AFTER_FRAMES)\n",
                 static_cast<long long>(frames));
    return;
  }
  if (settings.exit_after_frames && frames >= *settings.exit_after_frames &&
      !session.exit_requested)
    begin_stopping(handle, session);
}

namespace api {
namespace {

const XrGraphicsBindingOpenGLXlibKHR* find_opengl_binding(const void* next) {
  for (auto* s = static_cast<const XrBaseInStructure*>(next); s != nullptr; s = s->next)
    if (s->type == XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR)
      return reinterpret_cast<const XrGraphicsBindingOpenGLXlibKHR*>(s);
  return nullptr;
}

}  // namespace

XrResult xrCreateSession(XrInstance instance, const XrSessionCreateInfo* info, XrSession* session) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    Instance* live = find_instance(instance);
    if (live == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (!has_type(info, XR_TYPE_SESSION_CREATE_INFO) || session == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSessionCreateInfo");
    if (info->systemId != kSystemId)
      return fail(XR_ERROR_SYSTEM_INVALID, where, "unknown system");
    if (info->createFlags != 0)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "createFlags must be 0");
    auto created = std::make_unique<Session>();
    if (const auto* gl = find_opengl_binding(info->next)) {
      if (!live->opengl)
        return fail(XR_ERROR_VALIDATION_FAILURE, where,
                    "an OpenGL binding without XR_KHR_opengl_enable");
      if (!live->graphics_requirements_queried)
        return fail(XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING, where,
                    "xrGetOpenGLGraphicsRequirementsKHR was not called");
      if (gl->xDisplay == nullptr || gl->glxContext == nullptr)
        return fail(XR_ERROR_GRAPHICS_DEVICE_INVALID, where, "no display or GLX context");
      created->graphics = Graphics::kOpenGL;
      created->x_display = gl->xDisplay;
      created->glx_drawable = gl->glxDrawable;
      created->glx_context = gl->glxContext;
    } else if (live->headless) {
      created->graphics = Graphics::kHeadless;
    } else {
      return fail(XR_ERROR_GRAPHICS_DEVICE_INVALID, where,
                  "no graphics binding (and XR_MND_headless not enabled)");
    }
    if (rt.sessions.size() > 0)
      return fail(XR_ERROR_LIMIT_REACHED, where, "one session at a time");
    if (live->spare_poses != nullptr) {
      created->poses = std::move(live->spare_poses);
    } else {
      auto poses = make_pose_source(live->settings);
      if (!poses)
        return fail(XR_ERROR_INITIALIZATION_FAILED, where, poses.error());
      created->poses = std::move(poses).value();
    }
    created->epoch_ns = monotonic_now_ns();
    created->local_in_stage = local_space_origin(created->poses->sample(0.0));
    const std::uint64_t handle = rt.sessions.insert(std::move(created));
    Session& s = *rt.sessions.find(handle);
    queue_session_state(handle, s, XR_SESSION_STATE_IDLE);
    queue_session_state(handle, s, XR_SESSION_STATE_READY);
    *session = as_handle<XrSession>(handle);
    return XR_SUCCESS;
  });
}

XrResult xrDestroySession(XrSession session) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s, true); XR_FAILED(r))
      return r;
    destroy_session_objects(raw(session));
    runtime().frame_begun.notify_all();
    return XR_SUCCESS;
  });
}

XrResult xrBeginSession(XrSession session, const XrSessionBeginInfo* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_SESSION_BEGIN_INFO))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSessionBeginInfo");
    if (s->running)
      return fail(XR_ERROR_SESSION_RUNNING, where, "the session is running");
    if (s->seen_state != XR_SESSION_STATE_READY)
      return fail(XR_ERROR_SESSION_NOT_READY, where,
                  "the session is not READY (the application has not seen that state)");
    // A headless session ignores the view configuration (XR_MND_headless).
    if (s->graphics != Graphics::kHeadless) {
      if (!is_known_view_configuration(info->primaryViewConfigurationType))
        return fail(XR_ERROR_VALIDATION_FAILURE, where, "unknown view configuration type");
      if (!is_supported_view_configuration(info->primaryViewConfigurationType))
        return fail(XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED, where,
                    "only XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO");
    }
    s->running = true;
    s->exit_requested = false;
    s->timing.emplace(runtime().instance->settings.refresh_hz, monotonic_now_ns());
    s->waits_not_begun = 0;
    s->frame_begun = false;
    if (s->graphics == Graphics::kHeadless) {
      queue_session_state(raw(session), *s, XR_SESSION_STATE_SYNCHRONIZED);
      queue_session_state(raw(session), *s, XR_SESSION_STATE_VISIBLE);
      queue_session_state(raw(session), *s, XR_SESSION_STATE_FOCUSED);
    }
    return XR_SUCCESS;
  });
}

XrResult xrEndSession(XrSession session) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!s->running)
      return fail(XR_ERROR_SESSION_NOT_RUNNING, where, "the session is not running");
    if (s->seen_state != XR_SESSION_STATE_STOPPING)
      return fail(XR_ERROR_SESSION_NOT_STOPPING, where,
                  "the session is not STOPPING (the application has not seen that state)");
    s->running = false;
    s->frame_begun = false;
    s->waits_not_begun = 0;
    runtime().frame_begun.notify_all();
    queue_session_state(raw(session), *s, XR_SESSION_STATE_IDLE);
    if (s->exit_requested)
      queue_session_state(raw(session), *s, XR_SESSION_STATE_EXITING);
    return XR_SUCCESS;
  });
}

XrResult xrRequestExitSession(XrSession session) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!s->running)
      return fail(XR_ERROR_SESSION_NOT_RUNNING, where, "the session is not running");
    begin_stopping(raw(session), *s);
    return XR_SUCCESS;
  });
}

}  // namespace api
}  // namespace egoreach::simxr
