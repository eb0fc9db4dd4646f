#include "device_paths.h"

#include <algorithm>
#include <iterator>

#include "interaction_profiles.h"
#include "runtime.h"

namespace egoreach::simxr {
namespace {

constexpr std::string_view kRolePrefix = "/user/vive_tracker_htcx/role/";
constexpr std::string_view kCoreTopLevelPaths[] = {
    "/user/hand/left", "/user/hand/right", "/user/head", "/user/gamepad", "/user/treadmill"};

}  // namespace

std::string device_user_path(int device) {
  if (device == tracking::kLeft)
    return "/user/hand/left";
  if (device == tracking::kRight)
    return "/user/hand/right";
  return std::string(kRolePrefix) + tracking::tracker_role_name(tracker_role(device));
}

int device_index(const Instance& instance, std::string_view user_path) {
  if (user_path == "/user/hand/left")
    return tracking::kLeft;
  if (user_path == "/user/hand/right")
    return tracking::kRight;
  if (!instance.trackers || !user_path.starts_with(kRolePrefix))
    return -1;
  const std::string_view role = user_path.substr(kRolePrefix.size());
  for (int device = tracking::kHandCount; device < kDeviceCount; ++device)
    if (role == tracking::tracker_role_name(tracker_role(device)))
      return device;
  return -1;
}

int device_index(const Instance& instance, XrPath user_path) {
  const std::string* text = instance.paths.find(user_path);
  return text == nullptr ? -1 : device_index(instance, *text);
}

bool is_connected(const Instance& instance, int device) {
  if (!is_tracker_device(device))
    return device >= 0 && device < kDeviceCount;
  return instance.trackers &&
         instance.settings.trackers[static_cast<std::size_t>(device - tracking::kHandCount)];
}

bool is_top_level_user_path(const Instance& instance, std::string_view path) {
  if (std::find(std::begin(kCoreTopLevelPaths), std::end(kCoreTopLevelPaths), path) !=
      std::end(kCoreTopLevelPaths))
    return true;
  if (!instance.trackers)
    return false;
  const InteractionProfile& trackers = *find_interaction_profile(kViveTrackerProfile);
  return std::find(trackers.user_paths.begin(), trackers.user_paths.end(), path) !=
         trackers.user_paths.end();
}

}  // namespace egoreach::simxr
