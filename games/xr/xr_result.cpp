#include "xr/xr_result.h"

#include <array>

namespace egoreach::xr {

std::string result_name(XrInstance instance, XrResult result) {
  if (instance != XR_NULL_HANDLE) {
    std::array<char, XR_MAX_RESULT_STRING_SIZE> name{};
    if (xrResultToString(instance, result, name.data()) == XR_SUCCESS)
      return name.data();
  }
  switch (result) {
    case XR_ERROR_RUNTIME_UNAVAILABLE:
      return "XR_ERROR_RUNTIME_UNAVAILABLE";
    case XR_ERROR_RUNTIME_FAILURE:
      return "XR_ERROR_RUNTIME_FAILURE";
    case XR_ERROR_INITIALIZATION_FAILED:
      return "XR_ERROR_INITIALIZATION_FAILED";
    case XR_ERROR_EXTENSION_NOT_PRESENT:
      return "XR_ERROR_EXTENSION_NOT_PRESENT";
    case XR_ERROR_API_VERSION_UNSUPPORTED:
      return "XR_ERROR_API_VERSION_UNSUPPORTED";
    default:
      return "XrResult " + std::to_string(static_cast<int>(result));
  }
}

Error xr_error(XrInstance instance, const char* call, XrResult result) {
  std::string message = std::string(call) + ": " + result_name(instance, result);
  switch (result) {
    case XR_ERROR_RUNTIME_UNAVAILABLE:
    case XR_ERROR_RUNTIME_FAILURE:
    case XR_ERROR_INSTANCE_LOST:
      message +=
          " (no OpenXR runtime could be started: install and start the headset's runtime "
          "(SteamVR, Monado, Meta Quest Link) and make it the active OpenXR runtime, or set "
          "XR_RUNTIME_JSON to its manifest; without a headset, use --desktop)";
      break;
    case XR_ERROR_FORM_FACTOR_UNAVAILABLE:
      message += " (the headset is not connected or not ready: connect it and try again)";
      break;
    case XR_ERROR_FORM_FACTOR_UNSUPPORTED:
      message += " (the OpenXR runtime has no head-mounted display)";
      break;
    case XR_ERROR_SESSION_LOST:
      message += " (the headset was disconnected or its runtime failed)";
      break;
    default:
      break;
  }
  return make_error(std::move(message));
}

}  // namespace egoreach::xr
