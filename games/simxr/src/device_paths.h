#pragma once
// The simulated devices an action can read, by index into per-device arrays: the two hands'
// controllers (0 /user/hand/left, 1 /user/hand/right, as tracking::kLeft and kRight), then
// one Vive tracker per role the runtime simulates (2 + tracking::TrackerRole:
// /user/vive_tracker_htcx/role/left_elbow, right_elbow, chest, waist). Trackers of other
// roles are never connected.

#include <string>
#include <string_view>

#include <openxr/openxr.h>

#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::simxr {

struct Instance;

inline constexpr int kDeviceCount = tracking::kHandCount + tracking::kTrackerRoleCount;

inline constexpr bool is_tracker_device(int device) {
  return device >= tracking::kHandCount && device < kDeviceCount;
}
inline constexpr tracking::TrackerRole tracker_role(int device) {
  return static_cast<tracking::TrackerRole>(device - tracking::kHandCount);
}

// "/user/hand/left", ..., "/user/vive_tracker_htcx/role/waist".
std::string device_user_path(int device);
// The device of a user path; -1 for another path, and for a tracker's when the instance did
// not enable XR_HTCX_vive_tracker_interaction.
int device_index(const Instance& instance, std::string_view user_path);
int device_index(const Instance& instance, XrPath user_path);
// The device is there: a hand's controller always, a tracker when the settings wear it.
bool is_connected(const Instance& instance, int device);

// A top-level user path an action may name as a subaction path: the hands, head, gamepad,
// treadmill, and every tracker role's path when the instance enabled the tracker extension.
bool is_top_level_user_path(const Instance& instance, std::string_view path);

}  // namespace egoreach::simxr
