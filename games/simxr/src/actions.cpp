#include "actions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>

#include "api.h"
#include "entry_points.h"
#include "interaction_profiles.h"
#include "session.h"
#include "spaces.h"

namespace egoreach::simxr {

float component_value(const DeviceSample& sample, int device, const std::string& subpath) {
  const bool select =
      subpath.starts_with("/input/select/") || subpath.starts_with("/input/trigger/");
  return select && !is_tracker_device(device) && sample.select[static_cast<std::size_t>(device)]
             ? 1.0f
             : 0.0f;
}

namespace api {
namespace {

constexpr std::string_view kProfilePreference[] = {
    "/interaction_profiles/oculus/touch_controller",
    "/interaction_profiles/valve/index_controller",
    "/interaction_profiles/htc/vive_controller",
    "/interaction_profiles/microsoft/motion_controller",
    "/interaction_profiles/khr/simple_controller",
    "/interaction_profiles/oculus/go_controller",
    "/interaction_profiles/google/daydream_controller",
};

// A name of [a-z0-9-_.], non-empty and nul-terminated within its array.
template <std::size_t N>
bool is_valid_name(const char (&name)[N]) {
  if (std::memchr(name, '\0', N) == nullptr || name[0] == '\0')
    return false;
  for (const char* c = name; *c != '\0'; ++c)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-' || *c == '_' ||
          *c == '.'))
      return false;
  return true;
}

template <std::size_t N>
bool is_valid_localized_name(const char (&name)[N]) {
  return std::memchr(name, '\0', N) != nullptr && name[0] != '\0';
}

bool is_action_type(XrActionType type) {
  return type == XR_ACTION_TYPE_BOOLEAN_INPUT || type == XR_ACTION_TYPE_FLOAT_INPUT ||
         type == XR_ACTION_TYPE_VECTOR2F_INPUT || type == XR_ACTION_TYPE_POSE_INPUT ||
         type == XR_ACTION_TYPE_VIBRATION_OUTPUT;
}

bool is_attached_to(const ActionData& action, std::uint64_t session) {
  const ActionSet* set = runtime().action_sets.find(action.set);
  return set != nullptr && std::find(set->attached_to.begin(), set->attached_to.end(), session) !=
                               set->attached_to.end();
}

// The devices a query reads: every one for XR_NULL_PATH, or the subaction path's.
struct DeviceSet {
  std::array<int, kDeviceCount> devices{};
  int count = 0;
};

// The devices a query with `subaction` reads, or an error code.
XrResult query_devices(const char* function, const ActionData& action, XrPath subaction,
                       DeviceSet* out) {
  out->count = 0;
  if (subaction == XR_NULL_PATH) {
    for (int device = 0; device < kDeviceCount; ++device)
      out->devices[static_cast<std::size_t>(out->count++)] = device;
    return XR_SUCCESS;
  }
  const Instance& instance = *runtime().instance;
  if (instance.paths.find(subaction) == nullptr)
    return fail(XR_ERROR_PATH_INVALID, function, "unknown subaction path");
  if (std::find(action.subaction_paths.begin(), action.subaction_paths.end(), subaction) ==
      action.subaction_paths.end())
    return fail(XR_ERROR_PATH_UNSUPPORTED, function,
                "the subaction path is not one of action '" + action.name + "'");
  const int device = device_index(instance, subaction);
  if (device >= 0)
    out->devices[static_cast<std::size_t>(out->count++)] = device;
  return XR_SUCCESS;
}

// The action of an XrActionStateGetInfo / XrHapticActionInfo, attached to the session and of
// the type wanted (any type when none is).
XrResult find_attached_action(const char* function, std::uint64_t session, XrAction handle,
                              std::optional<XrActionType> type, ActionData** out) {
  Action* action = runtime().actions.find(raw(handle));
  if (action == nullptr)
    return fail(XR_ERROR_HANDLE_INVALID, function, "unknown action");
  if (!is_attached_to(*action->data, session))
    return fail(XR_ERROR_ACTIONSET_NOT_ATTACHED, function,
                "the action set of '" + action->data->name + "' is not attached to the session");
  if (type && action->data->type != *type)
    return fail(XR_ERROR_ACTION_TYPE_MISMATCH, function,
                "action '" + action->data->name + "' is of another type");
  *out = action->data.get();
  return XR_SUCCESS;
}

// The combined state of the devices asked for.
ActionData::State combined(const ActionData& action, const DeviceSet& asked) {
  ActionData::State result;
  for (int i = 0; i < asked.count; ++i) {
    const ActionData::State& s = action.state[static_cast<std::size_t>(asked.devices[i])];
    if (!s.active)
      continue;
    if (!result.active || std::fabs(s.value) > std::fabs(result.value)) {
      const bool boolean = result.boolean || s.boolean;
      result = s;
      result.boolean = boolean;
    }
    result.boolean = result.boolean || s.boolean;
    result.active = true;
  }
  return result;
}

// An action state getter: the structures' and the action's types, the asked hands' state
// combined, then fill(out, state) writes the type's own fields.
template <typename Out, typename Fill>
XrResult get_action_state(const char* function, XrSession session, const XrActionStateGetInfo* info,
                          Out* out, XrStructureType out_type, XrActionType action_type,
                          Fill&& fill) {
  return guarded(function, [&]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (!has_type(out, out_type))
      return fail(XR_ERROR_VALIDATION_FAILURE, function, "the state has the wrong structure type");
    Session* s = nullptr;
    if (const XrResult r = find_session(function, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_ACTION_STATE_GET_INFO))
      return fail(XR_ERROR_VALIDATION_FAILURE, function, "not an XrActionStateGetInfo");
    ActionData* action = nullptr;
    if (const XrResult r =
            find_attached_action(function, raw(session), info->action, action_type, &action);
        XR_FAILED(r))
      return r;
    DeviceSet asked;
    if (const XrResult r = query_devices(function, *action, info->subactionPath, &asked);
        XR_FAILED(r))
      return r;
    const ActionData::State state = combined(*action, asked);
    fill(*out, state);
    out->isActive = state.active ? XR_TRUE : XR_FALSE;
    return XR_SUCCESS;
  });
}

// The session, the vibration action and the devices an XrHapticActionInfo names.
struct HapticTarget {
  Session* session = nullptr;
  ActionData* action = nullptr;
  DeviceSet devices;
};

XrResult find_haptic_target(const char* function, XrSession session, const XrHapticActionInfo* info,
                            HapticTarget* out) {
  if (const XrResult r = find_session(function, session, &out->session); XR_FAILED(r))
    return r;
  if (!has_type(info, XR_TYPE_HAPTIC_ACTION_INFO))
    return fail(XR_ERROR_VALIDATION_FAILURE, function, "not an XrHapticActionInfo");
  if (const XrResult r = find_attached_action(function, raw(session), info->action,
                                              XR_ACTION_TYPE_VIBRATION_OUTPUT, &out->action);
      XR_FAILED(r))
    return r;
  return query_devices(function, *out->action, info->subactionPath, &out->devices);
}

// write(user path) for each of the target's devices that has a bound haptic output.
template <typename Write>
void for_each_bound_device(const HapticTarget& target, Write&& write) {
  for (int i = 0; i < target.devices.count; ++i) {
    const int device = target.devices.devices[static_cast<std::size_t>(i)];
    if (!target.action->bound[static_cast<std::size_t>(device)].empty())
      write(device_user_path(device));
  }
}

std::string component_label(std::string_view subpath) {
  // "/input/trigger/value" -> "trigger value"
  std::string label;
  for (char c : subpath.substr(subpath.find('/', 1) + 1))
    label += c == '/' || c == '_' ? ' ' : c;
  return label;
}

}  // namespace

XrResult xrCreateActionSet(XrInstance instance, const XrActionSetCreateInfo* info,
                           XrActionSet* set) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    if (find_instance(instance) == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (!has_type(info, XR_TYPE_ACTION_SET_CREATE_INFO) || set == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrActionSetCreateInfo");
    if (info->actionSetName[0] == '\0')
      return fail(XR_ERROR_NAME_INVALID, where, "empty actionSetName");
    if (!is_valid_name(info->actionSetName))
      return fail(XR_ERROR_PATH_FORMAT_INVALID, where, "actionSetName is not [a-z0-9-_.]+");
    if (!is_valid_localized_name(info->localizedActionSetName))
      return fail(XR_ERROR_LOCALIZED_NAME_INVALID, where, "empty localizedActionSetName");
    for (const std::uint64_t handle : rt.action_sets.handles()) {
      const ActionSet& other = *rt.action_sets.find(handle);
      if (other.name == info->actionSetName)
        return fail(XR_ERROR_NAME_DUPLICATED, where,
                    "an action set named '" + other.name + "' exists");
      if (other.localized_name == info->localizedActionSetName)
        return fail(XR_ERROR_LOCALIZED_NAME_DUPLICATED, where,
                    "an action set localized '" + other.localized_name + "' exists");
    }
    auto created = std::make_unique<ActionSet>();
    created->name = info->actionSetName;
    created->localized_name = info->localizedActionSetName;
    created->priority = info->priority;
    *set = as_handle<XrActionSet>(rt.action_sets.insert(std::move(created)));
    return XR_SUCCESS;
  });
}

XrResult xrDestroyActionSet(XrActionSet set) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    if (rt.action_sets.find(raw(set)) == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown action set");
    // Its actions go with it; their data stays with the action spaces that use it.
    rt.actions.erase_if([&](const Action& action) { return action.data->set == raw(set); });
    rt.action_sets.erase(raw(set));
    return XR_SUCCESS;
  });
}

XrResult xrCreateAction(XrActionSet set, const XrActionCreateInfo* info, XrAction* action) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    ActionSet* parent = rt.action_sets.find(raw(set));
    if (parent == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown action set");
    if (!has_type(info, XR_TYPE_ACTION_CREATE_INFO) || action == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrActionCreateInfo");
    if (!parent->attached_to.empty())
      return fail(XR_ERROR_ACTIONSETS_ALREADY_ATTACHED, where,
                  "action set '" + parent->name + "' is attached");
    if (info->actionName[0] == '\0')
      return fail(XR_ERROR_NAME_INVALID, where, "empty actionName");
    if (!is_valid_name(info->actionName))
      return fail(XR_ERROR_PATH_FORMAT_INVALID, where, "actionName is not [a-z0-9-_.]+");
    if (!is_valid_localized_name(info->localizedActionName))
      return fail(XR_ERROR_LOCALIZED_NAME_INVALID, where, "empty localizedActionName");
    if (!is_action_type(info->actionType))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "unknown action type");
    if (info->countSubactionPaths > 0 && info->subactionPaths == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "null subactionPaths");
    std::vector<XrPath> subactions;
    for (std::uint32_t i = 0; i < info->countSubactionPaths; ++i) {
      const XrPath path = info->subactionPaths[i];
      const std::string* text = rt.instance->paths.find(path);
      if (text == nullptr)
        return fail(XR_ERROR_PATH_INVALID, where, "unknown subaction path");
      if (!is_top_level_user_path(*rt.instance, *text) ||
          std::find(subactions.begin(), subactions.end(), path) != subactions.end())
        return fail(XR_ERROR_PATH_UNSUPPORTED, where,
                    "subaction path " + *text + " is not a top-level user path, or repeated");
      subactions.push_back(path);
    }
    for (const auto& other : parent->actions) {
      if (other->name == info->actionName)
        return fail(XR_ERROR_NAME_DUPLICATED, where,
                    "an action named '" + other->name + "' exists");
      if (other->localized_name == info->localizedActionName)
        return fail(XR_ERROR_LOCALIZED_NAME_DUPLICATED, where,
                    "an action localized '" + other->localized_name + "' exists");
    }
    auto data = std::make_shared<ActionData>();
    data->set = raw(set);
    data->name = info->actionName;
    data->localized_name = info->localizedActionName;
    data->type = info->actionType;
    data->subaction_paths = std::move(subactions);
    parent->actions.push_back(data);
    auto created = std::make_unique<Action>();
    created->data = std::move(data);
    *action = as_handle<XrAction>(rt.actions.insert(std::move(created)));
    return XR_SUCCESS;
  });
}

XrResult xrDestroyAction(XrAction action) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    Action* found = rt.actions.find(raw(action));
    if (found == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown action");
    rt.actions.erase(raw(action));  // the set keeps its data: bindings and spaces still work
    return XR_SUCCESS;
  });
}

XrResult xrSuggestInteractionProfileBindings(XrInstance instance,
                                             const XrInteractionProfileSuggestedBinding* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    Instance* live = find_instance(instance);
    if (live == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (!has_type(info, XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING))
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "not an XrInteractionProfileSuggestedBinding");
    if (info->countSuggestedBindings == 0 || info->suggestedBindings == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "no suggested bindings");
    const std::string* profile_path = live->paths.find(info->interactionProfile);
    if (profile_path == nullptr)
      return fail(XR_ERROR_PATH_INVALID, where, "unknown interaction profile path");
    const InteractionProfile* profile = find_interaction_profile(*profile_path);
    if (profile == nullptr || (profile->path == kViveTrackerProfile && !live->trackers))
      return fail(XR_ERROR_PATH_UNSUPPORTED, where,
                  "interaction profile " + *profile_path + " is not one the runtime knows");
    std::vector<SuggestedBinding> bindings;
    for (std::uint32_t i = 0; i < info->countSuggestedBindings; ++i) {
      const XrActionSuggestedBinding& b = info->suggestedBindings[i];
      const Action* action = rt.actions.find(raw(b.action));
      if (action == nullptr)
        return fail(XR_ERROR_HANDLE_INVALID, where,
                    "binding " + std::to_string(i) + ": unknown action");
      const std::string* path = live->paths.find(b.binding);
      if (path == nullptr)
        return fail(XR_ERROR_PATH_INVALID, where,
                    "binding " + std::to_string(i) + ": unknown path");
      if (!resolve_binding(*profile, *path))
        return fail(XR_ERROR_PATH_UNSUPPORTED, where,
                    *path + " is not a component of " + *profile_path);
      bindings.push_back(SuggestedBinding{action->data, *path});
    }
    if (live->any_attached)
      return fail(XR_ERROR_ACTIONSETS_ALREADY_ATTACHED, where,
                  "action sets are attached to a session");
    live->suggested[*profile_path] = std::move(bindings);  // replaces earlier suggestions
    return XR_SUCCESS;
  });
}

XrResult xrAttachSessionActionSets(XrSession session, const XrSessionActionSetsAttachInfo* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO) || info->countActionSets == 0 ||
        info->actionSets == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "not an XrSessionActionSetsAttachInfo with action sets");
    for (std::uint32_t i = 0; i < info->countActionSets; ++i)
      if (rt.action_sets.find(raw(info->actionSets[i])) == nullptr)
        return fail(XR_ERROR_HANDLE_INVALID, where, "unknown action set");
    if (!s->attached_sets.empty())
      return fail(XR_ERROR_ACTIONSETS_ALREADY_ATTACHED, where,
                  "the session's action sets are attached already");
    Instance& instance = *rt.instance;
    for (std::uint32_t i = 0; i < info->countActionSets; ++i) {
      const std::uint64_t set = raw(info->actionSets[i]);
      if (std::find(s->attached_sets.begin(), s->attached_sets.end(), set) ==
          s->attached_sets.end()) {
        s->attached_sets.push_back(set);
        rt.action_sets.find(set)->attached_to.push_back(raw(session));
      }
    }
    instance.any_attached = true;
    // The hands' profile: the first of the preference list the application suggested
    // bindings for (or any other controller profile it suggested).
    s->profile.clear();
    for (const std::string_view candidate : kProfilePreference)
      if (instance.suggested.contains(std::string(candidate))) {
        s->profile = candidate;
        break;
      }
    for (const auto& [suggested, bindings] : instance.suggested)
      if (s->profile.empty() && suggested != kViveTrackerProfile)
        s->profile = suggested;
    // Binds a profile's suggestions for the devices that are connected.
    const auto bind = [&](const std::string& profile_path) {
      const InteractionProfile& profile = *find_interaction_profile(profile_path);
      for (const SuggestedBinding& b : instance.suggested[profile_path]) {
        if (!is_attached_to(*b.action, raw(session)))
          continue;
        const auto target = resolve_binding(profile, b.path);
        const int device = device_index(instance, target->user_path);
        const auto& subactions = b.action->subaction_paths;
        const bool declared =
            subactions.empty() ||
            std::find(subactions.begin(), subactions.end(),
                      instance.paths.lookup(target->user_path)) != subactions.end();
        if (device >= 0 && is_connected(instance, device) && declared)
          b.action->bound[static_cast<std::size_t>(device)].emplace_back(target->subpath);
      }
    };
    if (!s->profile.empty())
      bind(s->profile);
    // Trackers have their own profile, in use beside the controllers'.
    s->trackers_bound =
        instance.trackers && instance.suggested.contains(std::string(kViveTrackerProfile));
    if (s->trackers_bound)
      bind(std::string(kViveTrackerProfile));
    XrEventDataBuffer event{};
    auto& changed = *reinterpret_cast<XrEventDataInteractionProfileChanged*>(&event);
    changed.type = XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED;
    changed.next = nullptr;
    changed.session = session;
    queue_event(event);
    return XR_SUCCESS;
  });
}

XrResult xrGetCurrentInteractionProfile(XrSession session, XrPath top_level,
                                        XrInteractionProfileState* state) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(state, XR_TYPE_INTERACTION_PROFILE_STATE))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrInteractionProfileState");
    if (s->attached_sets.empty())
      return fail(XR_ERROR_ACTIONSET_NOT_ATTACHED, where, "no action sets attached");
    Instance& instance = *runtime().instance;
    const std::string* path = instance.paths.find(top_level);
    if (path == nullptr)
      return fail(XR_ERROR_PATH_INVALID, where, "unknown path");
    if (!is_top_level_user_path(instance, *path))
      return fail(XR_ERROR_PATH_UNSUPPORTED, where, *path + " is not a top-level user path");
    const int device = device_index(instance, top_level);
    std::string_view profile;
    if (device >= 0 && !is_tracker_device(device))
      profile = s->profile;
    else if (device >= 0 && is_connected(instance, device) && s->trackers_bound)
      profile = kViveTrackerProfile;
    state->interactionProfile = profile.empty() ? XR_NULL_PATH : *instance.paths.intern(profile);
    return XR_SUCCESS;
  });
}

XrResult xrSyncActions(XrSession session, const XrActionsSyncInfo* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_ACTIONS_SYNC_INFO) ||
        (info->countActiveActionSets > 0 && info->activeActionSets == nullptr))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrActionsSyncInfo");
    std::vector<std::pair<ActionSet*, XrPath>> active;
    for (std::uint32_t i = 0; i < info->countActiveActionSets; ++i) {
      const XrActiveActionSet& a = info->activeActionSets[i];
      ActionSet* set = rt.action_sets.find(raw(a.actionSet));
      if (set == nullptr)
        return fail(XR_ERROR_HANDLE_INVALID, where, "unknown action set");
      if (std::find(set->attached_to.begin(), set->attached_to.end(), raw(session)) ==
          set->attached_to.end())
        return fail(XR_ERROR_ACTIONSET_NOT_ATTACHED, where,
                    "action set '" + set->name + "' is not attached to the session");
      if (a.subactionPath != XR_NULL_PATH) {
        if (rt.instance->paths.find(a.subactionPath) == nullptr)
          return fail(XR_ERROR_PATH_INVALID, where, "unknown subaction path");
        const bool used = std::any_of(set->actions.begin(), set->actions.end(), [&](const auto& d) {
          return std::find(d->subaction_paths.begin(), d->subaction_paths.end(), a.subactionPath) !=
                 d->subaction_paths.end();
        });
        if (!used)
          return fail(XR_ERROR_PATH_UNSUPPORTED, where,
                      "no action of set '" + set->name + "' has that subaction path");
      }
      active.emplace_back(set, a.subactionPath);
    }
    ++s->syncs;
    if (s->graphics == Graphics::kHeadless) {
      s->frames_submitted = std::max(s->waits, s->syncs);
      count_frame(raw(session), *s);
    }
    const bool focused = s->queued_state == XR_SESSION_STATE_FOCUSED;
    const XrTime time = s->last_predicted_ns > 0 ? s->last_predicted_ns : monotonic_now_ns();
    const DeviceSample& sample = sample_devices(*s, time);
    for (const std::uint64_t set_handle : s->attached_sets) {
      const ActionSet& set = *rt.action_sets.find(set_handle);
      const auto it = std::find_if(active.begin(), active.end(),
                                   [&](const auto& a) { return a.first == &set; });
      for (const auto& action : set.actions) {
        for (int device = 0; device < kDeviceCount; ++device) {
          ActionData::State& state = action->state[static_cast<std::size_t>(device)];
          const bool device_active =
              it != active.end() &&
              (it->second == XR_NULL_PATH || device_index(*rt.instance, it->second) == device);
          const auto& bound = action->bound[static_cast<std::size_t>(device)];
          const bool now_active = focused && device_active && !bound.empty();
          float value = 0.0f;
          for (const std::string& component : bound)
            value = std::max(value, component_value(sample, device, component));
          const bool boolean = value > 0.5f;
          const bool was_active = state.active;
          state.changed = now_active && was_active &&
                          (action->type == XR_ACTION_TYPE_BOOLEAN_INPUT ? boolean != state.boolean
                                                                        : value != state.value);
          if (state.changed || (now_active && !was_active))
            state.last_change = time;
          state.active = now_active;
          state.boolean = now_active && boolean;
          state.value = now_active ? value : 0.0f;
        }
      }
    }
    return focused ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
  });
}

XrResult xrGetActionStateBoolean(XrSession session, const XrActionStateGetInfo* info,
                                 XrActionStateBoolean* state) {
  return get_action_state(__func__, session, info, state, XR_TYPE_ACTION_STATE_BOOLEAN,
                          XR_ACTION_TYPE_BOOLEAN_INPUT, [](auto& out, const ActionData::State& s) {
                            out.currentState = s.boolean ? XR_TRUE : XR_FALSE;
                            out.changedSinceLastSync = s.changed ? XR_TRUE : XR_FALSE;
                            out.lastChangeTime = s.last_change;
                          });
}

XrResult xrGetActionStateFloat(XrSession session, const XrActionStateGetInfo* info,
                               XrActionStateFloat* state) {
  return get_action_state(__func__, session, info, state, XR_TYPE_ACTION_STATE_FLOAT,
                          XR_ACTION_TYPE_FLOAT_INPUT, [](auto& out, const ActionData::State& s) {
                            out.currentState = s.value;
                            out.changedSinceLastSync = s.changed ? XR_TRUE : XR_FALSE;
                            out.lastChangeTime = s.last_change;
                          });
}

XrResult xrGetActionStateVector2f(XrSession session, const XrActionStateGetInfo* info,
                                  XrActionStateVector2f* state) {
  return get_action_state(__func__, session, info, state, XR_TYPE_ACTION_STATE_VECTOR2F,
                          XR_ACTION_TYPE_VECTOR2F_INPUT, [](auto& out, const ActionData::State& s) {
                            out.currentState = XrVector2f{0.0f, 0.0f};  // the thumbsticks rest
                            out.changedSinceLastSync = XR_FALSE;
                            out.lastChangeTime = s.last_change;
                          });
}

XrResult xrGetActionStatePose(XrSession session, const XrActionStateGetInfo* info,
                              XrActionStatePose* state) {
  return get_action_state(__func__, session, info, state, XR_TYPE_ACTION_STATE_POSE,
                          XR_ACTION_TYPE_POSE_INPUT, [](auto&, const ActionData::State&) {});
}

XrResult xrEnumerateBoundSourcesForAction(XrSession session,
                                          const XrBoundSourcesForActionEnumerateInfo* info,
                                          uint32_t capacity, uint32_t* count, XrPath* sources) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO))
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "not an XrBoundSourcesForActionEnumerateInfo");
    ActionData* action = nullptr;
    if (const XrResult r =
            find_attached_action(where, raw(session), info->action, std::nullopt, &action);
        XR_FAILED(r))
      return r;
    Instance& instance = *runtime().instance;
    std::vector<XrPath> paths;
    for (int device = 0; device < kDeviceCount; ++device)
      for (const std::string& component : action->bound[static_cast<std::size_t>(device)])
        paths.push_back(*instance.paths.intern(device_user_path(device) + component));
    return two_call(where, capacity, count, sources, static_cast<std::uint32_t>(paths.size()),
                    [&](XrPath& path, std::uint32_t i) {
                      path = paths[i];
                      return true;
                    });
  });
}

XrResult xrGetInputSourceLocalizedName(XrSession session,
                                       const XrInputSourceLocalizedNameGetInfo* info,
                                       uint32_t capacity, uint32_t* count, char* buffer) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrInputSourceLocalizedNameGetInfo");
    const XrInputSourceLocalizedNameFlags all =
        XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT |
        XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT |
        XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT;
    if (info->whichComponents == 0 || (info->whichComponents & ~all) != 0)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "whichComponents");
    if (s->attached_sets.empty())
      return fail(XR_ERROR_ACTIONSET_NOT_ATTACHED, where, "no action sets attached");
    const std::string* path = runtime().instance->paths.find(info->sourcePath);
    if (path == nullptr)
      return fail(XR_ERROR_PATH_INVALID, where, "unknown source path");
    const Instance& instance = *runtime().instance;
    int device = -1;
    std::string user;
    for (int d = 0; d < kDeviceCount && device < 0; ++d) {
      user = device_user_path(d);
      if (path->starts_with(user + "/") && device_index(instance, user) == d)
        device = d;
    }
    if (device < 0)
      return fail(XR_ERROR_PATH_UNSUPPORTED, where, *path + " is not a bound source");
    std::string name;
    const auto add = [&](const std::string& part) { name += (name.empty() ? "" : " ") + part; };
    if ((info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT) != 0)
      add(device == tracking::kLeft ? "Left Hand"
          : device == tracking::kRight
              ? "Right Hand"
              : component_label("/role/" +
                                std::string(tracking::tracker_role_name(tracker_role(device)))));
    if ((info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT) != 0)
      add(is_tracker_device(device) ? "Simulated Vive Tracker" : "Simulated Controller");
    if ((info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT) != 0)
      add(component_label(std::string_view(*path).substr(user.size())));
    return two_call(where, capacity, count, buffer, static_cast<std::uint32_t>(name.size() + 1),
                    [&](char& c, std::uint32_t i) {
                      c = i < name.size() ? name[i] : '\0';
                      return true;
                    });
  });
}

XrResult xrApplyHapticFeedback(XrSession session, const XrHapticActionInfo* info,
                               const XrHapticBaseHeader* feedback) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    HapticTarget target;
    if (const XrResult r = find_haptic_target(where, session, info, &target); XR_FAILED(r))
      return r;
    if (!has_type(feedback, XR_TYPE_HAPTIC_VIBRATION))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrHapticVibration");
    const auto& vibration = *reinterpret_cast<const XrHapticVibration*>(feedback);
    if (!(vibration.amplitude >= 0.0f && vibration.amplitude <= 1.0f) ||
        !(vibration.frequency >= 0.0f) || vibration.duration < XR_MIN_HAPTIC_DURATION)
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "amplitude outside [0, 1], a negative frequency or duration");
    if (target.session->queued_state != XR_SESSION_STATE_FOCUSED)
      return XR_SESSION_NOT_FOCUSED;
    if (HapticsLog* log = runtime().haptics_log.get())
      for_each_bound_device(target, [&](const std::string& device) {
        log->apply(runtime_now_ns(*target.session), target.action->name, device, vibration.duration,
                   vibration.frequency, vibration.amplitude);
      });
    return XR_SUCCESS;
  });
}

XrResult xrStopHapticFeedback(XrSession session, const XrHapticActionInfo* info) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    HapticTarget target;
    if (const XrResult r = find_haptic_target(where, session, info, &target); XR_FAILED(r))
      return r;
    if (target.session->queued_state != XR_SESSION_STATE_FOCUSED)
      return XR_SESSION_NOT_FOCUSED;
    if (HapticsLog* log = runtime().haptics_log.get())
      for_each_bound_device(target, [&](const std::string& device) {
        log->stop(runtime_now_ns(*target.session), target.action->name, device);
      });
    return XR_SUCCESS;
  });
}

}  // namespace api
}  // namespace egoreach::simxr
