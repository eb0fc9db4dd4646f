// xrGetSystem and the system's properties, view configurations, blend modes and graphics
// requirements.

#include "system.h"

#include <cstring>

#include "api.h"
#include "entry_points.h"
#include "hand_tracking.h"
#include "runtime.h"

namespace egoreach::simxr {

XrFovf eye_fov(int view) {
  constexpr float kDeg = 0.017453292f;
  const float outer = -55.0f * kDeg, inner = 45.0f * kDeg;
  if (view == 0)
    return XrFovf{outer, inner, 50.0f * kDeg, -50.0f * kDeg};
  return XrFovf{-inner, -outer, 50.0f * kDeg, -50.0f * kDeg};
}

bool is_known_view_configuration(XrViewConfigurationType type) {
  return type == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO ||
         type == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO ||
         type == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_QUAD_VARJO ||
         type == XR_VIEW_CONFIGURATION_TYPE_SECONDARY_MONO_FIRST_PERSON_OBSERVER_MSFT;
}

namespace api {
namespace {

// The instance and a check of the system id; an error code otherwise.
XrResult check_system(const char* function, XrInstance instance, XrSystemId system,
                      Instance** out = nullptr) {
  Instance* live = find_instance(instance);
  if (live == nullptr)
    return fail(XR_ERROR_HANDLE_INVALID, function, "unknown instance");
  if (system != kSystemId)
    return fail(XR_ERROR_SYSTEM_INVALID, function, "unknown system " + std::to_string(system));
  if (out != nullptr)
    *out = live;
  return XR_SUCCESS;
}

XrResult check_view_configuration(const char* function, XrViewConfigurationType type) {
  if (!is_known_view_configuration(type))
    return fail(XR_ERROR_VALIDATION_FAILURE, function,
                "view configuration type " + std::to_string(type) + " is not an enumerant");
  if (!is_supported_view_configuration(type))
    return fail(XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED, function,
                "only XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO");
  return XR_SUCCESS;
}

}  // namespace

XrResult xrGetSystem(XrInstance instance, const XrSystemGetInfo* info, XrSystemId* system) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (find_instance(instance) == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (!has_type(info, XR_TYPE_SYSTEM_GET_INFO) || system == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSystemGetInfo");
    if (info->formFactor == XR_FORM_FACTOR_HANDHELD_DISPLAY)
      return fail(XR_ERROR_FORM_FACTOR_UNSUPPORTED, where, "a head-mounted display only");
    if (info->formFactor != XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "unknown form factor");
    *system = kSystemId;
    return XR_SUCCESS;
  });
}

XrResult xrGetSystemProperties(XrInstance instance, XrSystemId system,
                               XrSystemProperties* properties) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Instance* live = nullptr;
    if (const XrResult r = check_system(where, instance, system, &live); XR_FAILED(r))
      return r;
    if (!has_type(properties, XR_TYPE_SYSTEM_PROPERTIES))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSystemProperties");
    fill_hand_tracking_properties(*live, *properties);
    properties->systemId = kSystemId;
    properties->vendorId = 0;
    std::strncpy(properties->systemName, "EgoReach simulated headset",
                 sizeof properties->systemName - 1);
    properties->graphicsProperties.maxSwapchainImageWidth = 4096;
    properties->graphicsProperties.maxSwapchainImageHeight = 4096;
    properties->graphicsProperties.maxLayerCount = XR_MIN_COMPOSITION_LAYERS_SUPPORTED;
    properties->trackingProperties.orientationTracking = XR_TRUE;
    properties->trackingProperties.positionTracking = XR_TRUE;
    return XR_SUCCESS;
  });
}

XrResult xrEnumerateViewConfigurations(XrInstance instance, XrSystemId system, uint32_t capacity,
                                       uint32_t* count, XrViewConfigurationType* types) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (const XrResult r = check_system(where, instance, system); XR_FAILED(r))
      return r;
    return two_call(where, capacity, count, types, 1,
                    [](XrViewConfigurationType& type, std::uint32_t) {
                      type = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
                      return true;
                    });
  });
}

XrResult xrGetViewConfigurationProperties(XrInstance instance, XrSystemId system,
                                          XrViewConfigurationType type,
                                          XrViewConfigurationProperties* properties) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (const XrResult r = check_system(where, instance, system); XR_FAILED(r))
      return r;
    if (!has_type(properties, XR_TYPE_VIEW_CONFIGURATION_PROPERTIES))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrViewConfigurationProperties");
    if (const XrResult r = check_view_configuration(where, type); XR_FAILED(r))
      return r;
    properties->viewConfigurationType = type;
    properties->fovMutable = XR_FALSE;
    return XR_SUCCESS;
  });
}

XrResult xrEnumerateViewConfigurationViews(XrInstance instance, XrSystemId system,
                                           XrViewConfigurationType type, uint32_t capacity,
                                           uint32_t* count, XrViewConfigurationView* views) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Instance* live = nullptr;
    if (const XrResult r = check_system(where, instance, system, &live); XR_FAILED(r))
      return r;
    if (const XrResult r = check_view_configuration(where, type); XR_FAILED(r))
      return r;
    const Settings& s = live->settings;
    return two_call(where, capacity, count, views, 2,
                    [&](XrViewConfigurationView& view, std::uint32_t) {
                      if (view.type != XR_TYPE_VIEW_CONFIGURATION_VIEW)
                        return false;
                      view.recommendedImageRectWidth = s.eye_width;
                      view.recommendedImageRectHeight = s.eye_height;
                      view.maxImageRectWidth = 4096;
                      view.maxImageRectHeight = 4096;
                      view.recommendedSwapchainSampleCount = 1;
                      view.maxSwapchainSampleCount = 1;
                      return true;
                    });
  });
}

XrResult xrEnumerateEnvironmentBlendModes(XrInstance instance, XrSystemId system,
                                          XrViewConfigurationType type, uint32_t capacity,
                                          uint32_t* count, XrEnvironmentBlendMode* modes) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (const XrResult r = check_system(where, instance, system); XR_FAILED(r))
      return r;
    if (const XrResult r = check_view_configuration(where, type); XR_FAILED(r))
      return r;
    return two_call(where, capacity, count, modes, 1,
                    [](XrEnvironmentBlendMode& mode, std::uint32_t) {
                      mode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
                      return true;
                    });
  });
}

XrResult xrGetOpenGLGraphicsRequirementsKHR(XrInstance instance, XrSystemId system,
                                            XrGraphicsRequirementsOpenGLKHR* requirements) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Instance* live = nullptr;
    if (const XrResult r = check_system(where, instance, system, &live); XR_FAILED(r))
      return r;
    if (!has_type(requirements, XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrGraphicsRequirementsOpenGLKHR");
    // The runtime's own GL work (textures, read-back) is OpenGL 3.3 core.
    requirements->minApiVersionSupported = XR_MAKE_VERSION(3, 3, 0);
    requirements->maxApiVersionSupported = XR_MAKE_VERSION(4, 6, 0);
    live->graphics_requirements_queried = true;
    return XR_SUCCESS;
  });
}

}  // namespace api
}  // namespace egoreach::simxr
