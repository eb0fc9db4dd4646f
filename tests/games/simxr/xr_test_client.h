#pragma once
// A small OpenXR client for the simulated runtime's tests, through the standard loader:
// settings in the environment for one instance (the loader allows one a process, and
// unloads the runtime when it is destroyed), instance and session helpers, event polling.

#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <openxr/openxr.h>

namespace egoreach::test {

// Sets environment variables for its lifetime (the runtime reads them at xrCreateInstance).
class ScopedEnvironment {
 public:
  ScopedEnvironment(std::initializer_list<std::pair<std::string, std::string>> values);
  ~ScopedEnvironment();
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  std::map<std::string, std::optional<std::string>> saved_;
};

// xrCreateInstance with these extensions (and API layers); XR_NULL_HANDLE on failure, with
// the result in `result`.
XrInstance create_instance(const std::vector<const char*>& extensions, XrResult* result = nullptr,
                           const std::vector<const char*>& layers = {});
XrSystemId hmd_system(XrInstance instance);
// Destroys the instance create_instance last made, if a failed test left it alive (the
// loader refuses a second one); an already destroyed one is refused by the loader alone.
void destroy_last_instance();

template <typename Function>
Function instance_function(XrInstance instance, const char* name) {
  PFN_xrVoidFunction f = nullptr;
  if (XR_FAILED(xrGetInstanceProcAddr(instance, name, &f)))
    return nullptr;
  return reinterpret_cast<Function>(f);
}

// A headless session (XR_MND_headless must be enabled).
XrSession create_headless_session(XrInstance instance, XrResult* result = nullptr);

// Polls every queued event; returns the session states seen, in order.
std::vector<XrSessionState> poll_states(XrInstance instance,
                                        std::vector<XrStructureType>* other_events = nullptr);

// Polls until `state` is seen (at most `tries` polls, running frames in between when
// `run_frames`); true when seen.
bool wait_for_state(XrInstance instance, XrSession session, XrSessionState state, bool run_frames,
                    int tries = 400);

// One headless frame: xrWaitFrame, xrBeginFrame, xrEndFrame with no layers. Returns the
// first failing result, or XR_SUCCESS; `display_time` gets the predicted display time.
XrResult headless_frame(XrSession session, XrTime* display_time = nullptr);

XrPath path(XrInstance instance, const char* text);
std::string result_string(XrInstance instance, XrResult result);

}  // namespace egoreach::test
