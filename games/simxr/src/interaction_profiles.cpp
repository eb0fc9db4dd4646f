#include "interaction_profiles.h"

#include <array>

#include <openxr/openxr.h>

namespace egoreach::simxr {
namespace {

using enum ComponentType;

// The interaction profiles of OpenXR 1.0 (specification section 6.4, "Interaction Profile
// Paths") with their top-level user paths and input/output components. A component whose
// user path is empty exists for every user path of its profile.

constexpr std::array<std::string_view, 2> kKhrSimpleControllerUsers = {"/user/hand/left",
                                                                       "/user/hand/right"};
constexpr std::array<ProfileComponent, 5> kKhrSimpleControllerComponents = {{
    {"", "/input/select/click", kBoolean},
    {"", "/input/menu/click", kBoolean},
    {"", "/input/grip/pose", kPose},
    {"", "/input/aim/pose", kPose},
    {"", "/output/haptic", kVibration},
}};
constexpr std::array<std::string_view, 2> kGoogleDaydreamControllerUsers = {"/user/hand/left",
                                                                            "/user/hand/right"};
constexpr std::array<ProfileComponent, 8> kGoogleDaydreamControllerComponents = {{
    {"", "/input/select/click", kBoolean},
    {"", "/input/trackpad", kVector2f},
    {"", "/input/trackpad/x", kFloat},
    {"", "/input/trackpad/y", kFloat},
    {"", "/input/trackpad/click", kBoolean},
    {"", "/input/trackpad/touch", kBoolean},
    {"", "/input/grip/pose", kPose},
    {"", "/input/aim/pose", kPose},
}};
constexpr std::array<std::string_view, 2> kHtcViveControllerUsers = {"/user/hand/left",
                                                                     "/user/hand/right"};
constexpr std::array<ProfileComponent, 13> kHtcViveControllerComponents = {{
    {"", "/input/system/click", kBoolean},
    {"", "/input/squeeze/click", kBoolean},
    {"", "/input/menu/click", kBoolean},
    {"", "/input/trigger/click", kBoolean},
    {"", "/input/trigger/value", kFloat},
    {"", "/input/trackpad", kVector2f},
    {"", "/input/trackpad/x", kFloat},
    {"", "/input/trackpad/y", kFloat},
    {"", "/input/trackpad/click", kBoolean},
    {"", "/input/trackpad/touch", kBoolean},
    {"", "/input/grip/pose", kPose},
    {"", "/input/aim/pose", kPose},
    {"", "/output/haptic", kVibration},
}};
constexpr std::array<std::string_view, 1> kHtcViveProUsers = {"/user/head"};
constexpr std::array<ProfileComponent, 4> kHtcViveProComponents = {{
    {"", "/input/system/click", kBoolean},
    {"", "/input/volume_up/click", kBoolean},
    {"", "/input/volume_down/click", kBoolean},
    {"", "/input/mute_mic/click", kBoolean},
}};
constexpr std::array<std::string_view, 2> kMicrosoftMotionControllerUsers = {"/user/hand/left",
                                                                             "/user/hand/right"};
constexpr std::array<ProfileComponent, 15> kMicrosoftMotionControllerComponents = {{
    {"", "/input/menu/click", kBoolean},
    {"", "/input/squeeze/click", kBoolean},
    {"", "/input/trigger/value", kFloat},
    {"", "/input/thumbstick", kVector2f},
    {"", "/input/thumbstick/x", kFloat},
    {"", "/input/thumbstick/y", kFloat},
    {"", "/input/thumbstick/click", kBoolean},
    {"", "/input/trackpad", kVector2f},
    {"", "/input/trackpad/x", kFloat},
    {"", "/input/trackpad/y", kFloat},
    {"", "/input/trackpad/click", kBoolean},
    {"", "/input/trackpad/touch", kBoolean},
    {"", "/input/grip/pose", kPose},
    {"", "/input/aim/pose", kPose},
    {"", "/output/haptic", kVibration},
}};
constexpr std::array<std::string_view, 1> kMicrosoftXboxControllerUsers = {"/user/gamepad"};
constexpr std::array<ProfileComponent, 26> kMicrosoftXboxControllerComponents = {{
    {"", "/input/menu/click", kBoolean},
    {"", "/input/view/click", kBoolean},
    {"", "/input/a/click", kBoolean},
    {"", "/input/b/click", kBoolean},
    {"", "/input/x/click", kBoolean},
    {"", "/input/y/click", kBoolean},
    {"", "/input/dpad_down/click", kBoolean},
    {"", "/input/dpad_right/click", kBoolean},
    {"", "/input/dpad_up/click", kBoolean},
    {"", "/input/dpad_left/click", kBoolean},
    {"", "/input/shoulder_left/click", kBoolean},
    {"", "/input/shoulder_right/click", kBoolean},
    {"", "/input/thumbstick_left/click", kBoolean},
    {"", "/input/thumbstick_right/click", kBoolean},
    {"", "/input/trigger_left/value", kFloat},
    {"", "/input/trigger_right/value", kFloat},
    {"", "/input/thumbstick_left", kVector2f},
    {"", "/input/thumbstick_left/x", kFloat},
    {"", "/input/thumbstick_left/y", kFloat},
    {"", "/input/thumbstick_right", kVector2f},
    {"", "/input/thumbstick_right/x", kFloat},
    {"", "/input/thumbstick_right/y", kFloat},
    {"", "/output/haptic_left", kVibration},
    {"", "/output/haptic_right", kVibration},
    {"", "/output/haptic_left_trigger", kVibration},
    {"", "/output/haptic_right_trigger", kVibration},
}};
constexpr std::array<std::string_view, 2> kOculusGoControllerUsers = {"/user/hand/left",
                                                                      "/user/hand/right"};
constexpr std::array<ProfileComponent, 10> kOculusGoControllerComponents = {{
    {"", "/input/system/click", kBoolean},
    {"", "/input/trigger/click", kBoolean},
    {"", "/input/back/click", kBoolean},
    {"", "/input/trackpad", kVector2f},
    {"", "/input/trackpad/x", kFloat},
    {"", "/input/trackpad/y", kFloat},
    {"", "/input/trackpad/click", kBoolean},
    {"", "/input/trackpad/touch", kBoolean},
    {"", "/input/grip/pose", kPose},
    {"", "/input/aim/pose", kPose},
}};
constexpr std::array<std::string_view, 2> kOculusTouchControllerUsers = {"/user/hand/left",
                                                                         "/user/hand/right"};
constexpr std::array<ProfileComponent, 22> kOculusTouchControllerComponents = {{
    {"/user/hand/left", "/input/x/click", kBoolean},
    {"/user/hand/left", "/input/x/touch", kBoolean},
    {"/user/hand/left", "/input/y/click", kBoolean},
    {"/user/hand/left", "/input/y/touch", kBoolean},
    {"/user/hand/left", "/input/menu/click", kBoolean},
    {"/user/hand/right", "/input/a/click", kBoolean},
    {"/user/hand/right", "/input/a/touch", kBoolean},
    {"/user/hand/right", "/input/b/click", kBoolean},
    {"/user/hand/right", "/input/b/touch", kBoolean},
    {"/user/hand/right", "/input/system/click", kBoolean},
    {"", "/input/squeeze/value", kFloat},
    {"", "/input/trigger/value", kFloat},
    {"", "/input/trigger/touch", kBoolean},
    {"", "/input/thumbstick", kVector2f},
    {"", "/input/thumbstick/x", kFloat},
    {"", "/input/thumbstick/y", kFloat},
    {"", "/input/thumbstick/click", kBoolean},
    {"", "/input/thumbstick/touch", kBoolean},
    {"", "/input/thumbrest/touch", kBoolean},
    {"", "/input/grip/pose", kPose},
    {"", "/input/aim/pose", kPose},
    {"", "/output/haptic", kVibration},
}};
constexpr std::array<std::string_view, 2> kValveIndexControllerUsers = {"/user/hand/left",
                                                                        "/user/hand/right"};
constexpr std::array<ProfileComponent, 24> kValveIndexControllerComponents = {{
    {"", "/input/system/click", kBoolean},
    {"", "/input/system/touch", kBoolean},
    {"", "/input/a/click", kBoolean},
    {"", "/input/a/touch", kBoolean},
    {"", "/input/b/click", kBoolean},
    {"", "/input/b/touch", kBoolean},
    {"", "/input/squeeze/value", kFloat},
    {"", "/input/squeeze/force", kFloat},
    {"", "/input/trigger/click", kBoolean},
    {"", "/input/trigger/value", kFloat},
    {"", "/input/trigger/touch", kBoolean},
    {"", "/input/thumbstick", kVector2f},
    {"", "/input/thumbstick/x", kFloat},
    {"", "/input/thumbstick/y", kFloat},
    {"", "/input/thumbstick/click", kBoolean},
    {"", "/input/thumbstick/touch", kBoolean},
    {"", "/input/trackpad", kVector2f},
    {"", "/input/trackpad/x", kFloat},
    {"", "/input/trackpad/y", kFloat},
    {"", "/input/trackpad/force", kFloat},
    {"", "/input/trackpad/touch", kBoolean},
    {"", "/input/grip/pose", kPose},
    {"", "/input/aim/pose", kPose},
    {"", "/output/haptic", kVibration},
}};

// XR_HTCX_vive_tracker_interaction revision 1: every role a tracker can be given.
constexpr std::array<std::string_view, 13> kViveTrackerUsers = {
    "/user/vive_tracker_htcx/role/handheld_object", "/user/vive_tracker_htcx/role/left_foot",
    "/user/vive_tracker_htcx/role/right_foot",      "/user/vive_tracker_htcx/role/left_shoulder",
    "/user/vive_tracker_htcx/role/right_shoulder",  "/user/vive_tracker_htcx/role/left_elbow",
    "/user/vive_tracker_htcx/role/right_elbow",     "/user/vive_tracker_htcx/role/left_knee",
    "/user/vive_tracker_htcx/role/right_knee",      "/user/vive_tracker_htcx/role/waist",
    "/user/vive_tracker_htcx/role/chest",           "/user/vive_tracker_htcx/role/camera",
    "/user/vive_tracker_htcx/role/keyboard"};
constexpr std::array<ProfileComponent, 12> kViveTrackerComponents = {{
    {"", "/input/system/click", kBoolean},
    {"", "/input/menu/click", kBoolean},
    {"", "/input/trigger/click", kBoolean},
    {"", "/input/squeeze/click", kBoolean},
    {"", "/input/trigger/value", kFloat},
    {"", "/input/trackpad", kVector2f},
    {"", "/input/trackpad/x", kFloat},
    {"", "/input/trackpad/y", kFloat},
    {"", "/input/trackpad/click", kBoolean},
    {"", "/input/trackpad/touch", kBoolean},
    {"", "/input/grip/pose", kPose},
    {"", "/output/haptic", kVibration},
}};

constexpr std::array<InteractionProfile, 10> kProfiles = {{
    {"/interaction_profiles/khr/simple_controller", kKhrSimpleControllerUsers,
     kKhrSimpleControllerComponents},
    {"/interaction_profiles/google/daydream_controller", kGoogleDaydreamControllerUsers,
     kGoogleDaydreamControllerComponents},
    {"/interaction_profiles/htc/vive_controller", kHtcViveControllerUsers,
     kHtcViveControllerComponents},
    {"/interaction_profiles/htc/vive_pro", kHtcViveProUsers, kHtcViveProComponents},
    {"/interaction_profiles/microsoft/motion_controller", kMicrosoftMotionControllerUsers,
     kMicrosoftMotionControllerComponents},
    {"/interaction_profiles/microsoft/xbox_controller", kMicrosoftXboxControllerUsers,
     kMicrosoftXboxControllerComponents},
    {"/interaction_profiles/oculus/go_controller", kOculusGoControllerUsers,
     kOculusGoControllerComponents},
    {"/interaction_profiles/oculus/touch_controller", kOculusTouchControllerUsers,
     kOculusTouchControllerComponents},
    {"/interaction_profiles/valve/index_controller", kValveIndexControllerUsers,
     kValveIndexControllerComponents},
    {kViveTrackerProfile, kViveTrackerUsers, kViveTrackerComponents,
     XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME},
}};

}  // namespace

std::span<const InteractionProfile> interaction_profiles() {
  return kProfiles;
}

const InteractionProfile* find_interaction_profile(std::string_view path) {
  for (const InteractionProfile& profile : kProfiles)
    if (profile.path == path)
      return &profile;
  return nullptr;
}

std::optional<BindingTarget> resolve_binding(const InteractionProfile& profile,
                                             std::string_view binding) {
  for (const std::string_view user : profile.user_paths) {
    if (!binding.starts_with(user) || binding.size() <= user.size() || binding[user.size()] != '/')
      continue;
    const std::string_view rest = binding.substr(user.size());
    // A component, or its identifier alone (/input/trigger for /input/trigger/value): the
    // runtime then picks the component, the first one listed.
    const auto applies = [&](const ProfileComponent& c) {
      return c.user_path.empty() || c.user_path == user;
    };
    for (const ProfileComponent& component : profile.components)
      if (applies(component) && component.subpath == rest)
        return BindingTarget{user, component.subpath, component.type};
    for (const ProfileComponent& component : profile.components)
      if (applies(component) && component.subpath.starts_with(rest) &&
          component.subpath.size() > rest.size() && component.subpath[rest.size()] == '/')
        return BindingTarget{user, component.subpath, component.type};
  }
  return std::nullopt;
}

}  // namespace egoreach::simxr
