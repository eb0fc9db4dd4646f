// The frame loop: xrWaitFrame paces the application at the display's refresh, xrBeginFrame
// and xrEndFrame bracket its rendering; xrEndFrame checks every layer as the specification
// requires, dumps the eye images when asked, and counts the frame (exit and failure switches).

#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "api.h"
#include "entry_points.h"
#include "gl_context.h"
#include "session.h"
#include "spaces.h"

namespace egoreach::simxr::api {
namespace {

bool is_known_blend_mode(XrEnvironmentBlendMode mode) {
  return mode == XR_ENVIRONMENT_BLEND_MODE_OPAQUE || mode == XR_ENVIRONMENT_BLEND_MODE_ADDITIVE ||
         mode == XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND;
}

// A sub-image of a swapchain of this session, with a released image, inside its bounds.
XrResult check_sub_image(const char* function, std::uint64_t session,
                         const XrSwapchainSubImage& sub, Swapchain** out) {
  Swapchain* swapchain = runtime().swapchains.find(raw(sub.swapchain));
  if (swapchain == nullptr || swapchain->session != session)
    return fail(XR_ERROR_HANDLE_INVALID, function, "a layer names an unknown swapchain");
  if (!swapchain->last_released)
    return fail(XR_ERROR_LAYER_INVALID, function, "a layer's swapchain has no released image");
  const XrRect2Di& r = sub.imageRect;
  if (r.offset.x < 0 || r.offset.y < 0 || r.extent.width <= 0 || r.extent.height <= 0 ||
      static_cast<std::uint64_t>(r.offset.x) + static_cast<std::uint64_t>(r.extent.width) >
          swapchain->info.width ||
      static_cast<std::uint64_t>(r.offset.y) + static_cast<std::uint64_t>(r.extent.height) >
          swapchain->info.height)
    return fail(XR_ERROR_SWAPCHAIN_RECT_INVALID, function,
                "imageRect outside the swapchain's " + std::to_string(swapchain->info.width) + "x" +
                    std::to_string(swapchain->info.height));
  if (sub.imageArrayIndex >= swapchain->info.arraySize)
    return fail(XR_ERROR_VALIDATION_FAILURE, function, "imageArrayIndex beyond arraySize");
  *out = swapchain;
  return XR_SUCCESS;
}

XrResult check_projection(const char* function, std::uint64_t session, const Instance& instance,
                          const XrCompositionLayerProjection& layer) {
  if (layer.viewCount != 2 || layer.views == nullptr)
    return fail(XR_ERROR_VALIDATION_FAILURE, function,
                "a projection layer has " + std::to_string(layer.viewCount) +
                    " views; the stereo view configuration has 2");
  for (std::uint32_t i = 0; i < layer.viewCount; ++i) {
    const XrCompositionLayerProjectionView& view = layer.views[i];
    if (view.type != XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW)
      return fail(XR_ERROR_VALIDATION_FAILURE, function, "not an XrCompositionLayerProjectionView");
    if (!is_valid_pose(view.pose))
      return fail(XR_ERROR_POSE_INVALID, function, "a projection view's pose is invalid");
    Swapchain* swapchain = nullptr;
    if (const XrResult r = check_sub_image(function, session, view.subImage, &swapchain);
        XR_FAILED(r))
      return r;
    for (auto* s = static_cast<const XrBaseInStructure*>(view.next); s != nullptr; s = s->next) {
      if (s->type != XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR)
        continue;
      if (!instance.depth_layers)
        return fail(XR_ERROR_VALIDATION_FAILURE, function,
                    "depth info without XR_KHR_composition_layer_depth");
      const auto& depth = *reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(s);
      Swapchain* depth_swapchain = nullptr;
      if (const XrResult r = check_sub_image(function, session, depth.subImage, &depth_swapchain);
          XR_FAILED(r))
        return r;
      if (!(depth.minDepth >= 0.0f && depth.minDepth <= depth.maxDepth && depth.maxDepth <= 1.0f) ||
          !std::isfinite(depth.nearZ) || !std::isfinite(depth.farZ) || depth.nearZ == depth.farZ)
        return fail(XR_ERROR_VALIDATION_FAILURE, function, "depth info out of range");
    }
  }
  return XR_SUCCESS;
}

std::string pose_json(const XrPosef& p) {
  char text[256];
  std::snprintf(text, sizeof text,
                "{\"position\": [%.6f, %.6f, %.6f], \"orientation\": [%.7f, %.7f, %.7f, %.7f]}",
                static_cast<double>(p.position.x), static_cast<double>(p.position.y),
                static_cast<double>(p.position.z), static_cast<double>(p.orientation.x),
                static_cast<double>(p.orientation.y), static_cast<double>(p.orientation.z),
                static_cast<double>(p.orientation.w));
  return text;
}

// Reads back and queues every view of the first projection layer, with the frame's record.
void dump_frame(Session& session, const XrFrameEndInfo& end) {
  ImageDump& dump = *runtime().dump;
  if (!session_context_current(session)) {
    std::fprintf(stderr,
                 "egoreach-simxr: xrEndFrame: the OpenGL context is not current; "
                 "frame %lld not dumped\n",
                 static_cast<long long>(session.frames_submitted));
    return;
  }
  const XrCompositionLayerProjection* projection = nullptr;
  for (std::uint32_t i = 0; i < end.layerCount && projection == nullptr; ++i)
    if (end.layers[i]->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION)
      projection = reinterpret_cast<const XrCompositionLayerProjection*>(end.layers[i]);
  if (projection == nullptr)
    return;
  char stem[64];
  std::snprintf(stem, sizeof stem, "frame-%06lld",
                static_cast<long long>(session.frames_submitted));
  const Space* space = runtime().spaces.find(raw(projection->space));
  const auto space_in_stage = locate_in_stage(session, *space, end.displayTime);
  std::string json = "{\"frame\": " + std::to_string(session.frames_submitted) +
                     ", \"display_time_ns\": " + std::to_string(end.displayTime) + ", \"views\": [";
  for (std::uint32_t v = 0; v < projection->viewCount; ++v) {
    const XrCompositionLayerProjectionView& view = projection->views[v];
    const Swapchain& swapchain = *runtime().swapchains.find(raw(view.subImage.swapchain));
    const std::string name = std::string(stem) + "-view-" + std::to_string(v) + ".png";
    const XrRect2Di& rect = view.subImage.imageRect;
    dump.write_png(
        name,
        read_image_rgba8(swapchain, *swapchain.last_released, view.subImage.imageArrayIndex, rect),
        static_cast<std::uint32_t>(rect.extent.width),
        static_cast<std::uint32_t>(rect.extent.height));
    char fov[160];
    std::snprintf(fov, sizeof fov,
                  "{\"angle_left\": %.7f, \"angle_right\": %.7f, \"angle_up\": %.7f, "
                  "\"angle_down\": %.7f}",
                  static_cast<double>(view.fov.angleLeft), static_cast<double>(view.fov.angleRight),
                  static_cast<double>(view.fov.angleUp), static_cast<double>(view.fov.angleDown));
    json += std::string(v > 0 ? ", " : "") + "{\"image\": \"" + name +
            "\", \"width\": " + std::to_string(rect.extent.width) +
            ", \"height\": " + std::to_string(rect.extent.height) +
            ", \"pose\": " + pose_json(view.pose) + ", \"pose_in_stage\": " +
            (space_in_stage ? pose_json(to_xr(compose(*space_in_stage, from_xr(view.pose))))
                            : std::string("null")) +
            ", \"fov\": " + fov + "}";
  }
  json += "]}\n";
  dump.write_text(std::string(stem) + ".json", std::move(json));
}

}  // namespace

XrResult xrWaitFrame(XrSession session, const XrFrameWaitInfo* info, XrFrameState* state) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    Runtime& rt = runtime();
    std::unique_lock lock(rt.mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if ((info != nullptr && info->type != XR_TYPE_FRAME_WAIT_INFO) ||
        !has_type(state, XR_TYPE_FRAME_STATE))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrFrameWaitInfo / XrFrameState");
    if (!s->running)
      return fail(XR_ERROR_SESSION_NOT_RUNNING, where, "the session is not running");
    // A frame waited for and not yet begun: block until another thread begins it.
    rt.frame_begun.wait(lock, [&] {
      s = rt.sessions.find(raw(session));
      return s == nullptr || s->lost || !s->running || s->waits_not_begun == 0;
    });
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!s->running)
      return fail(XR_ERROR_SESSION_NOT_RUNNING, where, "the session is not running");
    // Free pacing: the next slot after the last one, at once.
    const bool free_pacing = rt.instance->settings.free_pacing;
    const FrameSlot slot = s->timing->next(free_pacing ? 0 : monotonic_now_ns());
    const XrDuration period = s->timing->period_ns();
    ++s->waits_not_begun;
    lock.unlock();
    if (!free_pacing)
      sleep_until_ns(slot.wake_ns);
    lock.lock();
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    state->predictedDisplayTime = slot.display_ns;
    state->predictedDisplayPeriod = period;
    state->shouldRender =
        s->graphics == Graphics::kOpenGL && (s->queued_state == XR_SESSION_STATE_VISIBLE ||
                                             s->queued_state == XR_SESSION_STATE_FOCUSED)
            ? XR_TRUE
            : XR_FALSE;
    s->last_predicted_ns = slot.display_ns;
    if (s->queued_state == XR_SESSION_STATE_FOCUSED && !s->focused) {
      s->focused = true;
      s->poses->focus(session_seconds(*s, slot.display_ns));
    }
    ++s->waits;
    if (s->queued_state == XR_SESSION_STATE_READY && !s->exit_requested)
      queue_session_state(raw(session), *s, XR_SESSION_STATE_SYNCHRONIZED);
    if (s->graphics == Graphics::kHeadless) {
      s->frames_submitted = std::max(s->waits, s->syncs);
      count_frame(raw(session), *s);
    }
    return XR_SUCCESS;
  });
}

XrResult xrBeginFrame(XrSession session, const XrFrameBeginInfo* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (info != nullptr && info->type != XR_TYPE_FRAME_BEGIN_INFO)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrFrameBeginInfo");
    if (!s->running)
      return fail(XR_ERROR_SESSION_NOT_RUNNING, where, "the session is not running");
    if (s->waits_not_begun == 0)
      return fail(XR_ERROR_CALL_ORDER_INVALID, where, "no xrWaitFrame before xrBeginFrame");
    --s->waits_not_begun;
    runtime().frame_begun.notify_all();
    if (s->frame_begun)
      return XR_FRAME_DISCARDED;  // the frame begun before was never ended
    s->frame_begun = true;
    return XR_SUCCESS;
  });
}

XrResult xrEndFrame(XrSession session, const XrFrameEndInfo* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_FRAME_END_INFO))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrFrameEndInfo");
    if (!s->running)
      return fail(XR_ERROR_SESSION_NOT_RUNNING, where, "the session is not running");
    if (!s->frame_begun)
      return fail(XR_ERROR_CALL_ORDER_INVALID, where, "xrEndFrame without xrBeginFrame");
    if (info->displayTime <= 0)
      return fail(XR_ERROR_TIME_INVALID, where, "displayTime " + std::to_string(info->displayTime));
    if (!is_known_blend_mode(info->environmentBlendMode))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "unknown environment blend mode");
    if (info->environmentBlendMode != XR_ENVIRONMENT_BLEND_MODE_OPAQUE)
      return fail(XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED, where, "only OPAQUE");
    if (info->layerCount > XR_MIN_COMPOSITION_LAYERS_SUPPORTED)
      return fail(XR_ERROR_LAYER_LIMIT_EXCEEDED, where,
                  std::to_string(info->layerCount) + " layers, at most 16");
    if (info->layerCount > 0 && info->layers == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "null layers");
    for (std::uint32_t i = 0; i < info->layerCount; ++i) {
      const XrCompositionLayerBaseHeader* layer = info->layers[i];
      if (layer == nullptr)
        return fail(XR_ERROR_LAYER_INVALID, where, "a null layer");
      const Space* space = rt.spaces.find(raw(layer->space));
      if (space == nullptr || space->session != raw(session))
        return fail(XR_ERROR_HANDLE_INVALID, where, "a layer's space is unknown");
      if (layer->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION) {
        const XrResult r =
            check_projection(where, raw(session), *rt.instance,
                             *reinterpret_cast<const XrCompositionLayerProjection*>(layer));
        if (XR_FAILED(r))
          return r;
      } else if (layer->type == XR_TYPE_COMPOSITION_LAYER_QUAD) {
        const auto& quad = *reinterpret_cast<const XrCompositionLayerQuad*>(layer);
        Swapchain* swapchain = nullptr;
        if (const XrResult r = check_sub_image(where, raw(session), quad.subImage, &swapchain);
            XR_FAILED(r))
          return r;
        if (!is_valid_pose(quad.pose))
          return fail(XR_ERROR_POSE_INVALID, where, "a quad layer's pose is invalid");
        if (!(quad.size.width > 0.0f) || !(quad.size.height > 0.0f) ||
            quad.eyeVisibility > XR_EYE_VISIBILITY_RIGHT)
          return fail(XR_ERROR_VALIDATION_FAILURE, where, "a quad layer's size or eyes");
      } else {
        return fail(XR_ERROR_LAYER_INVALID, where,
                    "layer type " + std::to_string(layer->type) + " is not supported");
      }
    }
    s->frame_begun = false;
    ++s->frames_submitted;
    if (rt.dump != nullptr && s->frames_submitted % rt.instance->settings.dump_every == 0)
      dump_frame(*s, *info);
    if (s->queued_state == XR_SESSION_STATE_SYNCHRONIZED && !s->exit_requested) {
      queue_session_state(raw(session), *s, XR_SESSION_STATE_VISIBLE);
      queue_session_state(raw(session), *s, XR_SESSION_STATE_FOCUSED);
    }
    count_frame(raw(session), *s);
    return XR_SUCCESS;
  });
}

}  // namespace egoreach::simxr::api
