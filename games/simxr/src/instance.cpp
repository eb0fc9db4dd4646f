// The instance: extensions, creation and destruction (which joins the runtime's threads, as
// the loader unloads the library right after), properties, events, strings and paths.

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include <openxr/openxr_reflection.h>

#include "api.h"
#include "entry_points.h"
#include "runtime.h"
#include "vive_trackers.h"

namespace egoreach::simxr::api {
namespace {

struct Extension {
  const char* name;
  std::uint32_t version;
};
constexpr Extension kExtensions[] = {
    {XR_KHR_OPENGL_ENABLE_EXTENSION_NAME, XR_KHR_opengl_enable_SPEC_VERSION},
    {XR_MND_HEADLESS_EXTENSION_NAME, XR_MND_headless_SPEC_VERSION},
    {XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME, XR_KHR_composition_layer_depth_SPEC_VERSION},
    {XR_EGOREACH_SIMULATED_PATIENT_EXTENSION_NAME, XR_EGOREACH_simulated_patient_SPEC_VERSION},
    {XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME,
     XR_HTCX_vive_tracker_interaction_SPEC_VERSION},
    {XR_EXT_HAND_TRACKING_EXTENSION_NAME, XR_EXT_hand_tracking_SPEC_VERSION},
};

// The extensions offered with these settings: the device extensions only when their devices
// are simulated (so a session without them runs the client's paths for a headset that has
// none).
std::vector<Extension> offered_extensions(const Settings* settings) {
  std::vector<Extension> offered;
  for (const Extension& e : kExtensions) {
    const std::string_view name(e.name);
    if (name == XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME &&
        (settings == nullptr || !settings->any_tracker()))
      continue;
    if (name == XR_EXT_HAND_TRACKING_EXTENSION_NAME &&
        (settings == nullptr || !settings->hand_tracking))
      continue;
    offered.push_back(e);
  }
  return offered;
}

void copy_name(char* out, std::size_t size, std::string_view name) {
  const std::size_t n = std::min(name.size(), size - 1);
  std::memcpy(out, name.data(), n);
  out[n] = '\0';
}

// Copies a nul-terminated string into a fixed array, bounded by its size.
template <std::size_t N>
bool bounded(const char (&text)[N]) {
  return std::memchr(text, '\0', N) != nullptr;
}

}  // namespace

XrResult xrEnumerateApiLayerProperties(uint32_t capacity, uint32_t* count,
                                       XrApiLayerProperties* properties) {
  return guarded(__func__, [&, where = __func__] {
    return two_call(where, capacity, count, properties, 0,
                    [](XrApiLayerProperties&, std::uint32_t) { return true; });
  });
}

XrResult xrEnumerateInstanceExtensionProperties(const char* layer_name, uint32_t capacity,
                                                uint32_t* count,
                                                XrExtensionProperties* properties) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    if (layer_name != nullptr)
      return fail(XR_ERROR_API_LAYER_NOT_PRESENT, where, "the runtime has no layers");
    // Malformed settings offer the base extensions; xrCreateInstance then says what is wrong.
    const auto settings = read_settings([](const char* name) { return std::getenv(name); });
    const std::vector<Extension> offered =
        offered_extensions(settings ? &settings.value() : nullptr);
    return two_call(where, capacity, count, properties, static_cast<std::uint32_t>(offered.size()),
                    [&](XrExtensionProperties& p, std::uint32_t i) {
                      if (p.type != XR_TYPE_EXTENSION_PROPERTIES)
                        return false;
                      copy_name(p.extensionName, sizeof p.extensionName, offered[i].name);
                      p.extensionVersion = offered[i].version;
                      return true;
                    });
  });
}

XrResult xrCreateInstance(const XrInstanceCreateInfo* info, XrInstance* instance) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    if (!has_type(info, XR_TYPE_INSTANCE_CREATE_INFO) || instance == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrInstanceCreateInfo");
    const XrApplicationInfo& app = info->applicationInfo;
    if (!bounded(app.applicationName) || !bounded(app.engineName))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "names not nul-terminated");
    if (app.applicationName[0] == '\0')
      return fail(XR_ERROR_NAME_INVALID, where, "empty application name");
    if (XR_VERSION_MAJOR(app.apiVersion) != 1 || XR_VERSION_MINOR(app.apiVersion) != 0)
      return fail(XR_ERROR_API_VERSION_UNSUPPORTED, where,
                  "the runtime implements OpenXR 1.0, the application asked for " +
                      std::to_string(XR_VERSION_MAJOR(app.apiVersion)) + "." +
                      std::to_string(XR_VERSION_MINOR(app.apiVersion)));
    if (info->createFlags != 0)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "createFlags must be 0");
    auto created = std::make_unique<Instance>();
    created->application_name = app.applicationName;
    auto settings = read_settings([](const char* name) { return std::getenv(name); });
    if (!settings)
      return fail(XR_ERROR_INITIALIZATION_FAILED, where, settings.error());
    created->settings = std::move(settings).value();
    const std::vector<Extension> offered = offered_extensions(&created->settings);
    for (std::uint32_t i = 0; i < info->enabledExtensionCount; ++i) {
      const char* name =
          info->enabledExtensionNames != nullptr ? info->enabledExtensionNames[i] : nullptr;
      if (name == nullptr)
        return fail(XR_ERROR_VALIDATION_FAILURE, where, "null extension name");
      const std::string_view n(name);
      if (std::none_of(offered.begin(), offered.end(),
                       [&](const Extension& e) { return n == e.name; }))
        return fail(XR_ERROR_EXTENSION_NOT_PRESENT, where,
                    "extension " + std::string(n) + " is not offered (see its setting)");
      if (n == XR_KHR_OPENGL_ENABLE_EXTENSION_NAME)
        created->opengl = true;
      else if (n == XR_MND_HEADLESS_EXTENSION_NAME)
        created->headless = true;
      else if (n == XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME)
        created->depth_layers = true;
      else if (n == XR_EGOREACH_SIMULATED_PATIENT_EXTENSION_NAME)
        created->patient = true;
      else if (n == XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME)
        created->trackers = true;
      else
        created->hand_tracking = true;
    }
    // A motion file that cannot be read fails here, before the application goes further.
    auto poses = make_pose_source(created->settings);
    if (!poses)
      return fail(XR_ERROR_INITIALIZATION_FAILED, where, poses.error());
    created->spare_poses = std::move(poses).value();
    if (created->trackers)
      connect_trackers(*created);

    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    if (rt.instance != nullptr)
      return fail(XR_ERROR_LIMIT_REACHED, where, "one instance at a time");
    if (created->settings.haptics_log) {
      auto log = HapticsLog::open(*created->settings.haptics_log);
      if (!log)
        return fail(XR_ERROR_INITIALIZATION_FAILED, where, log.error());
      rt.haptics_log = std::move(log).value();
    }
    if (created->settings.dump_dir)
      rt.dump = std::make_unique<ImageDump>(*created->settings.dump_dir);
    rt.instance = std::move(created);
    rt.instance_handle = next_handle();
    *instance = as_handle<XrInstance>(*rt.instance_handle);
    return XR_SUCCESS;
  });
}

XrResult xrDestroyInstance(XrInstance instance) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::unique_ptr<ImageDump> dump;
    {
      std::lock_guard lock(runtime().mutex);
      Runtime& rt = runtime();
      if (find_instance(instance) == nullptr)
        return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
      for (const std::uint64_t handle : rt.sessions.handles())
        destroy_session_objects(handle);
      rt.actions.clear();
      rt.action_sets.clear();
      rt.instance.reset();
      rt.instance_handle.reset();
      rt.haptics_log.reset();
      dump = std::move(rt.dump);
    }
    // The loader unloads the library when this returns: the writer thread must be done.
    dump.reset();
    return XR_SUCCESS;
  });
}

XrResult xrGetInstanceProperties(XrInstance instance, XrInstanceProperties* properties) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (find_instance(instance) == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (!has_type(properties, XR_TYPE_INSTANCE_PROPERTIES))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrInstanceProperties");
    properties->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
    copy_name(properties->runtimeName, sizeof properties->runtimeName,
              "EgoReach simulated runtime");
    return XR_SUCCESS;
  });
}

XrResult xrPollEvent(XrInstance instance, XrEventDataBuffer* event) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Instance* live = find_instance(instance);
    if (live == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (!has_type(event, XR_TYPE_EVENT_DATA_BUFFER))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrEventDataBuffer");
    if (live->events.empty())
      return XR_EVENT_UNAVAILABLE;
    *event = live->events.front();
    live->events.pop_front();
    if (event->type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
      const auto& changed = *reinterpret_cast<const XrEventDataSessionStateChanged*>(event);
      if (Session* session = runtime().sessions.find(raw(changed.session)))
        session->seen_state = changed.state;
    }
    return XR_SUCCESS;
  });
}

XrResult xrResultToString(XrInstance instance, XrResult value,
                          char buffer[XR_MAX_RESULT_STRING_SIZE]) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (find_instance(instance) == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (buffer == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "null buffer");
    copy_name(buffer, XR_MAX_RESULT_STRING_SIZE, result_name(value));
    return XR_SUCCESS;
  });
}

XrResult xrStructureTypeToString(XrInstance instance, XrStructureType value,
                                 char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (find_instance(instance) == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (buffer == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "null buffer");
    std::string name;
    switch (value) {
#define SIMXR_TYPE_NAME(type_name, type_value) \
  case type_name:                              \
    name = #type_name;                         \
    break;
      XR_LIST_ENUM_XrStructureType(SIMXR_TYPE_NAME)
#undef SIMXR_TYPE_NAME
          default : if (value == XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH) name =
                        "XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH";
      else if (value == XR_TYPE_SIMULATED_PATIENT_ANSWER_STATE_EGOREACH) name =
          "XR_TYPE_SIMULATED_PATIENT_ANSWER_STATE_EGOREACH";
      else name = "XR_UNKNOWN_STRUCTURE_TYPE_" + std::to_string(value);
    }
    copy_name(buffer, XR_MAX_STRUCTURE_NAME_SIZE, name);
    return XR_SUCCESS;
  });
}

XrResult xrStringToPath(XrInstance instance, const char* text, XrPath* path) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Instance* live = find_instance(instance);
    if (live == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    if (text == nullptr || path == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "null string or path");
    const std::size_t length = strnlen(text, XR_MAX_PATH_LENGTH);
    const auto atom = live->paths.intern(std::string_view(text, length));
    if (!atom || length >= XR_MAX_PATH_LENGTH)
      return fail(XR_ERROR_PATH_FORMAT_INVALID, where,
                  "'" + std::string(text, std::min<std::size_t>(length, 60)) +
                      "' is not a well-formed path");
    *path = *atom;
    return XR_SUCCESS;
  });
}

XrResult xrPathToString(XrInstance instance, XrPath path, uint32_t capacity, uint32_t* count,
                        char* buffer) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Instance* live = find_instance(instance);
    if (live == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    const std::string* text = live->paths.find(path);
    if (text == nullptr)
      return fail(XR_ERROR_PATH_INVALID, where, "unknown path " + std::to_string(path));
    return two_call(where, capacity, count, buffer, static_cast<std::uint32_t>(text->size() + 1),
                    [&](char& c, std::uint32_t i) {
                      c = i < text->size() ? (*text)[i] : '\0';
                      return true;
                    });
  });
}

}  // namespace egoreach::simxr::api
