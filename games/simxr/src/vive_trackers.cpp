#include "vive_trackers.h"

#include "api.h"
#include "entry_points.h"

namespace egoreach::simxr {

void connect_trackers(Instance& instance) {
  instance.connected_trackers = 0;
  for (int device = tracking::kHandCount; device < kDeviceCount; ++device) {
    if (!is_connected(instance, device))
      continue;
    const char* role = tracking::tracker_role_name(tracker_role(device));
    XrViveTrackerPathsHTCX& paths = instance.tracker_paths[instance.connected_trackers++];
    paths = {XR_TYPE_VIVE_TRACKER_PATHS_HTCX, nullptr, XR_NULL_PATH, XR_NULL_PATH};
    // The persistent path names the device (a serial number on real trackers).
    paths.persistentPath =
        *instance.paths.intern(std::string("/devices/htc/vive_tracker_htcx/simulated_") + role);
    paths.rolePath = *instance.paths.intern(device_user_path(device));
    XrEventDataBuffer buffer{};
    auto& event = *reinterpret_cast<XrEventDataViveTrackerConnectedHTCX*>(&buffer);
    event.type = XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX;
    event.next = nullptr;
    event.paths = &paths;
    instance.events.push_back(buffer);
  }
}

namespace api {

XrResult xrEnumerateViveTrackerPathsHTCX(XrInstance instance, uint32_t capacity, uint32_t* count,
                                         XrViveTrackerPathsHTCX* paths) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    const Instance* live = find_instance(instance);
    if (live == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (!live->trackers)
      return fail(XR_ERROR_FUNCTION_UNSUPPORTED, where,
                  "XR_HTCX_vive_tracker_interaction is not enabled");
    return two_call(where, capacity, count, paths, live->connected_trackers,
                    [&](XrViveTrackerPathsHTCX& out, std::uint32_t i) {
                      if (out.type != XR_TYPE_VIVE_TRACKER_PATHS_HTCX)
                        return false;
                      out.persistentPath = live->tracker_paths[i].persistentPath;
                      out.rolePath = live->tracker_paths[i].rolePath;
                      return true;
                    });
  });
}

}  // namespace api
}  // namespace egoreach::simxr
