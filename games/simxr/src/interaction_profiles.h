#pragma once
// The interaction profiles the runtime accepts suggested bindings for: every profile of
// OpenXR 1.0 and the Vive tracker's (XR_HTCX_vive_tracker_interaction, only when the
// instance enabled it), with its user paths and components, so that a binding the
// specification does not define is refused (XR_ERROR_PATH_UNSUPPORTED) and one it defines
// is accepted.

#include <optional>
#include <span>
#include <string_view>

namespace egoreach::simxr {

enum class ComponentType { kBoolean, kFloat, kVector2f, kPose, kVibration };

struct ProfileComponent {
  std::string_view user_path;  // empty: every user path of the profile
  std::string_view subpath;    // e.g. "/input/trigger/value"
  ComponentType type;
};

struct InteractionProfile {
  std::string_view path;  // e.g. "/interaction_profiles/khr/simple_controller"
  std::span<const std::string_view> user_paths;
  std::span<const ProfileComponent> components;
  std::string_view extension = {};  // the extension that defines it; empty: OpenXR 1.0
};

inline constexpr std::string_view kViveTrackerProfile =
    "/interaction_profiles/htc/vive_tracker_htcx";

std::span<const InteractionProfile> interaction_profiles();
const InteractionProfile* find_interaction_profile(std::string_view path);

// What a binding path of a profile names: its user path and the component.
struct BindingTarget {
  std::string_view user_path;
  std::string_view subpath;
  ComponentType type;
};
// Nullopt when the profile has no such component for that user path.
std::optional<BindingTarget> resolve_binding(const InteractionProfile& profile,
                                             std::string_view binding);

}  // namespace egoreach::simxr
