#include "swapchain.h"

#include <algorithm>
#include <bit>

#include "api.h"
#include "entry_points.h"
#include "session.h"

namespace egoreach::simxr::api {
namespace {

// The swapchain and its live session; XR_ERROR_SESSION_LOST once the session is lost.
XrResult find_swapchain(const char* function, XrSwapchain handle, Swapchain** swapchain,
                        Session** session = nullptr) {
  Swapchain* found = runtime().swapchains.find(raw(handle));
  if (found == nullptr)
    return fail(XR_ERROR_HANDLE_INVALID, function, "unknown swapchain");
  Session* owner = nullptr;
  if (const XrResult r = find_session(function, as_handle<XrSession>(found->session), &owner);
      XR_FAILED(r))
    return r;
  *swapchain = found;
  if (session != nullptr)
    *session = owner;
  return XR_SUCCESS;
}

}  // namespace

XrResult xrEnumerateSwapchainFormats(XrSession session, uint32_t capacity, uint32_t* count,
                                     int64_t* formats) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    // A headless session has no swapchains: it enumerates none (XR_MND_headless).
    const std::vector<std::int64_t> list = s->graphics == Graphics::kHeadless
                                               ? std::vector<std::int64_t>{}
                                               : runtime().instance->settings.swapchain_formats;
    return two_call(where, capacity, count, formats, static_cast<std::uint32_t>(list.size()),
                    [&](int64_t& format, std::uint32_t i) {
                      format = list[i];
                      return true;
                    });
  });
}

XrResult xrCreateSwapchain(XrSession session, const XrSwapchainCreateInfo* info,
                           XrSwapchain* swapchain) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_SWAPCHAIN_CREATE_INFO) || swapchain == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSwapchainCreateInfo");
    if (s->graphics == Graphics::kHeadless)
      return fail(XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED, where,
                  "a headless session has no swapchain formats");
    const auto& formats = runtime().instance->settings.swapchain_formats;
    if (std::find(formats.begin(), formats.end(), info->format) == formats.end())
      return fail(XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED, where,
                  "format " + std::to_string(info->format) +
                      " is not one xrEnumerateSwapchainFormats lists");
    const XrSwapchainCreateFlags known_flags =
        XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT | XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT;
    if ((info->createFlags & ~known_flags) != 0)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "unknown createFlags");
    if ((info->createFlags & XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT) != 0)
      return fail(XR_ERROR_FEATURE_UNSUPPORTED, where, "no protected content");
    if (info->width == 0 || info->height == 0 || info->width > 4096 || info->height > 4096 ||
        info->arraySize == 0 || info->arraySize > 64 || info->sampleCount == 0 ||
        info->mipCount == 0 || info->mipCount > std::bit_width(std::max(info->width, info->height)))
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "sizes: width and height 1 to 4096, arraySize 1 to 64, at least one sample "
                  "and mip level, no more levels than the size has");
    if (info->faceCount != 1 && info->faceCount != 6)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "faceCount must be 1 or 6");
    if (info->faceCount == 6)
      return fail(XR_ERROR_FEATURE_UNSUPPORTED, where, "no cube map swapchains");
    if (info->sampleCount > 1)
      return fail(XR_ERROR_FEATURE_UNSUPPORTED, where,
                  "sampleCount above maxSwapchainSampleCount (1)");
    if (!session_context_current(*s))
      return fail(XR_ERROR_RUNTIME_FAILURE, where,
                  "the session's OpenGL context is not current on this thread");
    auto created = std::make_unique<Swapchain>();
    created->session = raw(session);
    created->info = *info;
    created->info.next = nullptr;
    const std::uint32_t images =
        (info->createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) != 0 ? 1 : kSwapchainImageCount;
    std::string why;
    if (!create_textures(*created, images, why))
      return fail(XR_ERROR_RUNTIME_FAILURE, where, why);
    *swapchain = as_handle<XrSwapchain>(runtime().swapchains.insert(std::move(created)));
    return XR_SUCCESS;
  });
}

XrResult xrDestroySwapchain(XrSwapchain swapchain) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    Swapchain* found = rt.swapchains.find(raw(swapchain));
    if (found == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown swapchain");
    if (const Session* s = rt.sessions.find(found->session))
      delete_textures(*s, *found);
    rt.swapchains.erase(raw(swapchain));
    return XR_SUCCESS;
  });
}

XrResult xrEnumerateSwapchainImages(XrSwapchain swapchain, uint32_t capacity, uint32_t* count,
                                    XrSwapchainImageBaseHeader* images) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Swapchain* found = nullptr;
    if (const XrResult r = find_swapchain(where, swapchain, &found); XR_FAILED(r))
      return r;
    auto* gl = reinterpret_cast<XrSwapchainImageOpenGLKHR*>(images);
    return two_call(where, capacity, count, gl, static_cast<std::uint32_t>(found->textures.size()),
                    [&](XrSwapchainImageOpenGLKHR& image, std::uint32_t i) {
                      if (image.type != XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR)
                        return false;
                      image.image = found->textures[i];
                      return true;
                    });
  });
}

XrResult xrAcquireSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageAcquireInfo* info,
                                 uint32_t* index) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Swapchain* found = nullptr;
    if (const XrResult r = find_swapchain(where, swapchain, &found); XR_FAILED(r))
      return r;
    if ((info != nullptr && info->type != XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO) || index == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSwapchainImageAcquireInfo");
    const bool is_static = (found->info.createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) != 0;
    if (found->acquired.size() == found->textures.size() ||
        (is_static && found->last_released.has_value()))
      return fail(XR_ERROR_CALL_ORDER_INVALID, where,
                  is_static ? "a static swapchain's image was already released"
                            : "every image is acquired; release one first");
    *index = found->next_index;
    found->acquired.push_back(found->next_index);
    found->next_index =
        (found->next_index + 1) % static_cast<std::uint32_t>(found->textures.size());
    return XR_SUCCESS;
  });
}

XrResult xrWaitSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageWaitInfo* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Swapchain* found = nullptr;
    if (const XrResult r = find_swapchain(where, swapchain, &found); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSwapchainImageWaitInfo");
    if (found->acquired.empty() || found->waited)
      return fail(XR_ERROR_CALL_ORDER_INVALID, where,
                  found->acquired.empty() ? "no image is acquired"
                                          : "the acquired image was already waited on");
    found->waited = true;  // the compositor is never using an image it handed out
    return XR_SUCCESS;
  });
}

XrResult xrReleaseSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageReleaseInfo* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Swapchain* found = nullptr;
    if (const XrResult r = find_swapchain(where, swapchain, &found); XR_FAILED(r))
      return r;
    if (info != nullptr && info->type != XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSwapchainImageReleaseInfo");
    if (found->acquired.empty() || !found->waited)
      return fail(XR_ERROR_CALL_ORDER_INVALID, where, "no acquired image was waited on");
    found->last_released = found->acquired.front();
    found->acquired.pop_front();
    found->waited = false;
    return XR_SUCCESS;
  });
}

}  // namespace egoreach::simxr::api
