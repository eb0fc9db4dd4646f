#include "xr_test_client.h"

#include <cstdlib>
#include <cstring>

namespace egoreach::test {

namespace {
XrInstance last_instance = XR_NULL_HANDLE;
}  // namespace

ScopedEnvironment::ScopedEnvironment(
    std::initializer_list<std::pair<std::string, std::string>> values) {
  for (const auto& [name, value] : values) {
    const char* old = std::getenv(name.c_str());
    saved_[name] = old != nullptr ? std::optional<std::string>(old) : std::nullopt;
    setenv(name.c_str(), value.c_str(), 1);
  }
}

ScopedEnvironment::~ScopedEnvironment() {
  for (const auto& [name, value] : saved_) {
    if (value)
      setenv(name.c_str(), value->c_str(), 1);
    else
      unsetenv(name.c_str());
  }
}

XrInstance create_instance(const std::vector<const char*>& extensions, XrResult* result,
                           const std::vector<const char*>& layers) {
  XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
  std::strcpy(info.applicationInfo.applicationName, "test_simxr_client");
  info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.enabledExtensionNames = extensions.data();
  info.enabledApiLayerCount = static_cast<uint32_t>(layers.size());
  info.enabledApiLayerNames = layers.data();
  XrInstance instance = XR_NULL_HANDLE;
  const XrResult r = xrCreateInstance(&info, &instance);
  if (result != nullptr)
    *result = r;
  if (XR_SUCCEEDED(r))
    last_instance = instance;
  return XR_SUCCEEDED(r) ? instance : XR_NULL_HANDLE;
}

void destroy_last_instance() {
  if (last_instance != XR_NULL_HANDLE)
    xrDestroyInstance(last_instance);
  last_instance = XR_NULL_HANDLE;
}

XrSystemId hmd_system(XrInstance instance) {
  XrSystemGetInfo info{XR_TYPE_SYSTEM_GET_INFO};
  info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  return XR_SUCCEEDED(xrGetSystem(instance, &info, &system)) ? system : XR_NULL_SYSTEM_ID;
}

XrSession create_headless_session(XrInstance instance, XrResult* result) {
  XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
  info.systemId = hmd_system(instance);
  XrSession session = XR_NULL_HANDLE;
  const XrResult r = xrCreateSession(instance, &info, &session);
  if (result != nullptr)
    *result = r;
  return XR_SUCCEEDED(r) ? session : XR_NULL_HANDLE;
}

std::vector<XrSessionState> poll_states(XrInstance instance,
                                        std::vector<XrStructureType>* other_events) {
  std::vector<XrSessionState> states;
  XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
  while (xrPollEvent(instance, &event) == XR_SUCCESS) {
    if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED)
      states.push_back(reinterpret_cast<const XrEventDataSessionStateChanged&>(event).state);
    else if (other_events != nullptr)
      other_events->push_back(event.type);
    event = XrEventDataBuffer{XR_TYPE_EVENT_DATA_BUFFER};
  }
  return states;
}

bool wait_for_state(XrInstance instance, XrSession session, XrSessionState state, bool run_frames,
                    int tries) {
  for (int i = 0; i < tries; ++i) {
    for (const XrSessionState seen : poll_states(instance))
      if (seen == state)
        return true;
    if (run_frames && XR_FAILED(headless_frame(session)))
      return false;
  }
  return false;
}

XrResult headless_frame(XrSession session, XrTime* display_time) {
  XrFrameState state{XR_TYPE_FRAME_STATE};
  if (const XrResult r = xrWaitFrame(session, nullptr, &state); XR_FAILED(r))
    return r;
  if (display_time != nullptr)
    *display_time = state.predictedDisplayTime;
  if (const XrResult r = xrBeginFrame(session, nullptr); XR_FAILED(r))
    return r;
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.displayTime = state.predictedDisplayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  return xrEndFrame(session, &end);
}

XrPath path(XrInstance instance, const char* text) {
  XrPath p = XR_NULL_PATH;
  return XR_SUCCEEDED(xrStringToPath(instance, text, &p)) ? p : XR_NULL_PATH;
}

std::string result_string(XrInstance instance, XrResult result) {
  char text[XR_MAX_RESULT_STRING_SIZE] = {};
  if (XR_FAILED(xrResultToString(instance, result, text)))
    return std::to_string(result);
  return text;
}

}  // namespace egoreach::test
