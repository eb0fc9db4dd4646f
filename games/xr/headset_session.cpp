#include "xr/headset_session.h"

// clang-format off
#include "xr/openxr_platform.h"
// clang-format on

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "egoreach/simxr/simulated_patient_ext.h"
#include "render/camera.h"
#include "xr/session_lifecycle.h"
#include "xr/swapchain_format.h"
#include "xr/xr_result.h"

namespace egoreach::xr {
namespace {

constexpr std::array<const char*, 2> kHandPaths = {"/user/hand/left", "/user/hand/right"};

// The interaction profiles the actions are suggested for, with their inputs for select
// (a boolean action bound to a trigger's value takes the runtime's threshold).
struct Profile {
  const char* path;
  const char* select;
};
constexpr std::array<Profile, 4> kProfiles = {{
    {"/interaction_profiles/khr/simple_controller", "input/select/click"},
    {"/interaction_profiles/oculus/touch_controller", "input/trigger/value"},
    {"/interaction_profiles/valve/index_controller", "input/trigger/click"},
    {"/interaction_profiles/htc/vive_controller", "input/trigger/click"},
}};

bool listed(const std::vector<XrExtensionProperties>& extensions, const char* name) {
  return std::any_of(extensions.begin(), extensions.end(), [&](const XrExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

glm::vec3 to_glm(const XrVector3f& v) {
  return {v.x, v.y, v.z};
}
glm::quat to_glm(const XrQuaternionf& q) {
  return {q.w, q.x, q.y, q.z};
}
XrVector3f to_xr(glm::vec3 v) {
  return {v.x, v.y, v.z};
}

tracking::DevicePose to_device(const XrSpaceLocation& location) {
  tracking::DevicePose p;
  const XrSpaceLocationFlags needed =
      XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
  p.valid = (location.locationFlags & needed) == needed;
  if (p.valid) {
    p.position_m = to_glm(location.pose.position);
    p.orientation = glm::normalize(to_glm(location.pose.orientation));
  }
  return p;
}

}  // namespace

struct HeadsetSession::State {
  XrInstance instance = XR_NULL_HANDLE;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  XrSession session = XR_NULL_HANDLE;
  XrSpace world = XR_NULL_HANDLE;
  XrSpace view = XR_NULL_HANDLE;
  XrActionSet action_set = XR_NULL_HANDLE;
  XrAction grip_action = XR_NULL_HANDLE, aim_action = XR_NULL_HANDLE;
  XrAction select_action = XR_NULL_HANDLE, haptic_action = XR_NULL_HANDLE;
  XrAction tracker_action = XR_NULL_HANDLE;
  std::array<XrPath, tracking::kHandCount> hand_paths{};
  std::array<XrSpace, tracking::kHandCount> grip_spaces{}, aim_spaces{};
  std::array<XrPath, tracking::kTrackerRoleCount> tracker_paths{};
  std::array<XrSpace, tracking::kTrackerRoleCount> tracker_spaces{};
  std::array<XrHandTrackerEXT, tracking::kHandCount> hand_trackers{};
  PFN_xrLocateHandJointsEXT locate_hand_joints = nullptr;
  PFN_xrDestroyHandTrackerEXT destroy_hand_tracker = nullptr;
  PFN_xrSetSimulatedPatientSceneEGOREACH set_patient_scene = nullptr;
  XrEnvironmentBlendMode blend = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  bool headless = false;

  struct Eye {
    XrSwapchain swapchain = XR_NULL_HANDLE;
    std::vector<XrSwapchainImageOpenGLKHR> images;
    std::int32_t width = 0, height = 0;
    GLuint framebuffer = 0, depth = 0;
  };
  std::array<Eye, 2> eyes{};
  std::array<XrView, 2> views{};
  std::array<XrCompositionLayerProjectionView, 2> projection_views{};

  SessionLifecycle lifecycle;
  XrFrameState frame{XR_TYPE_FRAME_STATE};
  bool frame_begun = false;
  bool views_located = false;
  std::optional<XrTime> first_display_time;
  double last_time_s = -1.0;
  std::string description;
  bool waiting_told = false;

  Error fail(const char* call, XrResult result) { return xr_error(instance, call, result); }
  // A failure the session cannot survive: the lifecycle stops with it.
  Error stop(const char* call, XrResult result) {
    Error e = fail(call, result);
    lifecycle.on_failure(e.message);
    return e;
  }
  void handle(LifecycleAction action);
  void poll_events();
  ~State();
};

HeadsetSession::State::~State() {
  for (Eye& eye : eyes) {
    if (eye.framebuffer != 0)
      glDeleteFramebuffers(1, &eye.framebuffer);
    if (eye.depth != 0)
      glDeleteRenderbuffers(1, &eye.depth);
    if (eye.swapchain != XR_NULL_HANDLE)
      xrDestroySwapchain(eye.swapchain);
  }
  for (XrHandTrackerEXT tracker : hand_trackers) {
    if (tracker != XR_NULL_HANDLE && destroy_hand_tracker != nullptr)
      destroy_hand_tracker(tracker);
  }
  for (auto* spaces : {&grip_spaces, &aim_spaces}) {
    for (XrSpace space : *spaces) {
      if (space != XR_NULL_HANDLE)
        xrDestroySpace(space);
    }
  }
  for (XrSpace space : tracker_spaces) {
    if (space != XR_NULL_HANDLE)
      xrDestroySpace(space);
  }
  if (view != XR_NULL_HANDLE)
    xrDestroySpace(view);
  if (world != XR_NULL_HANDLE)
    xrDestroySpace(world);
  if (action_set != XR_NULL_HANDLE)
    xrDestroyActionSet(action_set);
  if (session != XR_NULL_HANDLE)
    xrDestroySession(session);
  if (instance != XR_NULL_HANDLE)
    xrDestroyInstance(instance);
}

void HeadsetSession::State::handle(LifecycleAction action) {
  if (action == LifecycleAction::kBeginSession) {
    XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
    begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    if (const XrResult r = xrBeginSession(session, &begin); XR_FAILED(r))
      stop("xrBeginSession", r);
    else
      lifecycle.on_begun();
  } else if (action == LifecycleAction::kEndSession) {
    if (const XrResult r = xrEndSession(session); XR_FAILED(r))
      stop("xrEndSession", r);
    lifecycle.on_ended();
  }
}

void HeadsetSession::State::poll_events() {
  for (;;) {
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    const XrResult r = xrPollEvent(instance, &event);
    if (r == XR_EVENT_UNAVAILABLE)
      return;
    if (XR_FAILED(r)) {
      stop("xrPollEvent", r);
      return;
    }
    switch (event.type) {
      case XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED: {
        const auto& changed = reinterpret_cast<const XrEventDataSessionStateChanged&>(event);
        if (changed.session == session)
          handle(lifecycle.on_state(changed.state));
        break;
      }
      case XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING:
        lifecycle.on_instance_loss();
        break;
      default:  // events lost, interaction profile or reference space changes: nothing to do
        break;
    }
  }
}

HeadsetSession::HeadsetSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
HeadsetSession::~HeadsetSession() = default;

Result<std::unique_ptr<HeadsetSession>> HeadsetSession::create(const HeadsetOptions& options) {
  auto s = std::make_unique<State>();
  s->headless = options.graphics == nullptr;

  std::uint32_t count = 0;
  if (const XrResult r = xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr);
      XR_FAILED(r))
    return xr_error(XR_NULL_HANDLE, "xrEnumerateInstanceExtensionProperties", r);
  std::vector<XrExtensionProperties> available(count, {XR_TYPE_EXTENSION_PROPERTIES});
  if (const XrResult r =
          xrEnumerateInstanceExtensionProperties(nullptr, count, &count, available.data());
      XR_FAILED(r))
    return xr_error(XR_NULL_HANDLE, "xrEnumerateInstanceExtensionProperties", r);
  std::vector<const char*> enabled;
  const char* graphics_extension =
      s->headless ? XR_MND_HEADLESS_EXTENSION_NAME : XR_KHR_OPENGL_ENABLE_EXTENSION_NAME;
  if (!listed(available, graphics_extension)) {
    return make_error(std::string("OpenXR: the runtime does not offer ") + graphics_extension +
                      (s->headless ? " (headless sessions): run with a display"
                                   : " (OpenGL rendering), which EgoReach needs"));
  }
  enabled.push_back(graphics_extension);
  const bool hand_tracking = listed(available, XR_EXT_HAND_TRACKING_EXTENSION_NAME);
  const bool trackers = listed(available, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME);
  const bool patient = listed(available, XR_EGOREACH_SIMULATED_PATIENT_EXTENSION_NAME);
  if (hand_tracking)
    enabled.push_back(XR_EXT_HAND_TRACKING_EXTENSION_NAME);
  if (trackers)
    enabled.push_back(XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME);
  if (patient)
    enabled.push_back(XR_EGOREACH_SIMULATED_PATIENT_EXTENSION_NAME);

  XrInstanceCreateInfo create{XR_TYPE_INSTANCE_CREATE_INFO};
  std::strncpy(create.applicationInfo.applicationName, "EgoReach",
               XR_MAX_APPLICATION_NAME_SIZE - 1);
  std::strncpy(create.applicationInfo.engineName, "EgoReach", XR_MAX_ENGINE_NAME_SIZE - 1);
  create.applicationInfo.applicationVersion = 1;
  create.applicationInfo.apiVersion = XR_CURRENT_API_VERSION;
  create.enabledExtensionCount = static_cast<std::uint32_t>(enabled.size());
  create.enabledExtensionNames = enabled.data();
  if (const XrResult r = xrCreateInstance(&create, &s->instance); XR_FAILED(r))
    return xr_error(XR_NULL_HANDLE, "xrCreateInstance", r);
  XrInstanceProperties runtime{XR_TYPE_INSTANCE_PROPERTIES};
  if (const XrResult r = xrGetInstanceProperties(s->instance, &runtime); XR_FAILED(r))
    return s->fail("xrGetInstanceProperties", r);

  XrSystemGetInfo system_info{XR_TYPE_SYSTEM_GET_INFO};
  system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  if (const XrResult r = xrGetSystem(s->instance, &system_info, &s->system); XR_FAILED(r))
    return s->fail("xrGetSystem", r);
  XrSystemProperties system{XR_TYPE_SYSTEM_PROPERTIES};
  XrSystemHandTrackingPropertiesEXT hand_properties{XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT};
  if (hand_tracking)
    system.next = &hand_properties;
  if (const XrResult r = xrGetSystemProperties(s->instance, s->system, &system); XR_FAILED(r))
    return s->fail("xrGetSystemProperties", r);

  std::array<XrViewConfigurationView, 2> view_configs{};
  std::uint32_t view_count = 0;
  for (XrViewConfigurationView& v : view_configs)
    v = {XR_TYPE_VIEW_CONFIGURATION_VIEW};
  if (const XrResult r = xrEnumerateViewConfigurationViews(
          s->instance, s->system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &view_count,
          nullptr);
      XR_FAILED(r))
    return s->fail("xrEnumerateViewConfigurationViews", r);
  if (view_count != 2)
    return make_error("OpenXR: the headset's stereo view configuration has " +
                      std::to_string(view_count) + " views, not 2");
  if (const XrResult r = xrEnumerateViewConfigurationViews(
          s->instance, s->system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &view_count,
          view_configs.data());
      XR_FAILED(r))
    return s->fail("xrEnumerateViewConfigurationViews", r);
  std::uint32_t blend_count = 0;
  if (const XrResult r = xrEnumerateEnvironmentBlendModes(s->instance, s->system,
                                                          XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO,
                                                          0, &blend_count, nullptr);
      XR_FAILED(r))
    return s->fail("xrEnumerateEnvironmentBlendModes", r);
  std::vector<XrEnvironmentBlendMode> blends(blend_count);
  if (const XrResult r = xrEnumerateEnvironmentBlendModes(s->instance, s->system,
                                                          XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO,
                                                          blend_count, &blend_count, blends.data());
      XR_FAILED(r))
    return s->fail("xrEnumerateEnvironmentBlendModes", r);
  if (blends.empty())
    return make_error("OpenXR: the headset lists no environment blend mode");
  s->blend =
      std::find(blends.begin(), blends.end(), XR_ENVIRONMENT_BLEND_MODE_OPAQUE) != blends.end()
          ? XR_ENVIRONMENT_BLEND_MODE_OPAQUE
          : blends.front();

  XrSessionCreateInfo session_info{XR_TYPE_SESSION_CREATE_INFO};
  session_info.systemId = s->system;
  XrGraphicsBindingOpenGLXlibKHR binding{XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR};
  if (!s->headless) {
    PFN_xrGetOpenGLGraphicsRequirementsKHR requirements_of = nullptr;
    if (const XrResult r =
            xrGetInstanceProcAddr(s->instance, "xrGetOpenGLGraphicsRequirementsKHR",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&requirements_of));
        XR_FAILED(r))
      return s->fail("xrGetInstanceProcAddr(xrGetOpenGLGraphicsRequirementsKHR)", r);
    XrGraphicsRequirementsOpenGLKHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR};
    if (const XrResult r = requirements_of(s->instance, s->system, &requirements); XR_FAILED(r))
      return s->fail("xrGetOpenGLGraphicsRequirementsKHR", r);
    const int gl = epoxy_gl_version();
    const XrVersion have = XR_MAKE_VERSION(gl / 10, gl % 10, 0);
    if (have < requirements.minApiVersionSupported) {
      return make_error(
          "OpenXR: the runtime needs OpenGL " +
          std::to_string(XR_VERSION_MAJOR(requirements.minApiVersionSupported)) + "." +
          std::to_string(XR_VERSION_MINOR(requirements.minApiVersionSupported)) +
          "; the context offers " + std::to_string(gl / 10) + "." + std::to_string(gl % 10));
    }
    const GlxBinding& g = *options.graphics;
    binding.xDisplay = static_cast<Display*>(g.display);
    binding.visualid = g.visual_id;
    binding.glxFBConfig = static_cast<GLXFBConfig>(g.fb_config);
    binding.glxDrawable = static_cast<GLXDrawable>(g.drawable);
    binding.glxContext = static_cast<GLXContext>(g.context);
    session_info.next = &binding;
  }
  if (const XrResult r = xrCreateSession(s->instance, &session_info, &s->session); XR_FAILED(r))
    return s->fail("xrCreateSession", r);

  // The world: STAGE when the runtime has it, else LOCAL with its origin moved down to the
  // floor under the seated head.
  std::uint32_t space_count = 0;
  if (const XrResult r = xrEnumerateReferenceSpaces(s->session, 0, &space_count, nullptr);
      XR_FAILED(r))
    return s->fail("xrEnumerateReferenceSpaces", r);
  std::vector<XrReferenceSpaceType> spaces(space_count);
  if (const XrResult r =
          xrEnumerateReferenceSpaces(s->session, space_count, &space_count, spaces.data());
      XR_FAILED(r))
    return s->fail("xrEnumerateReferenceSpaces", r);
  const bool stage =
      std::find(spaces.begin(), spaces.end(), XR_REFERENCE_SPACE_TYPE_STAGE) != spaces.end();
  XrReferenceSpaceCreateInfo world_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  world_info.referenceSpaceType =
      stage ? XR_REFERENCE_SPACE_TYPE_STAGE : XR_REFERENCE_SPACE_TYPE_LOCAL;
  world_info.poseInReferenceSpace.orientation.w = 1.0f;
  if (!stage)
    world_info.poseInReferenceSpace.position.y = -options.local_floor_below_head_m;
  if (const XrResult r = xrCreateReferenceSpace(s->session, &world_info, &s->world); XR_FAILED(r))
    return s->fail("xrCreateReferenceSpace", r);
  XrReferenceSpaceCreateInfo view_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  view_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_VIEW;
  view_info.poseInReferenceSpace.orientation.w = 1.0f;
  if (const XrResult r = xrCreateReferenceSpace(s->session, &view_info, &s->view); XR_FAILED(r))
    return s->fail("xrCreateReferenceSpace(VIEW)", r);

  // Actions: both hands' grip and aim poses, select and haptics; trackers by role.
  XrActionSetCreateInfo set_info{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::strcpy(set_info.actionSetName, "egoreach");
  std::strcpy(set_info.localizedActionSetName, "EgoReach");
  if (const XrResult r = xrCreateActionSet(s->instance, &set_info, &s->action_set); XR_FAILED(r))
    return s->fail("xrCreateActionSet", r);
  for (int h = 0; h < tracking::kHandCount; ++h) {
    if (const XrResult r = xrStringToPath(s->instance, kHandPaths[static_cast<std::size_t>(h)],
                                          &s->hand_paths[static_cast<std::size_t>(h)]);
        XR_FAILED(r))
      return s->fail("xrStringToPath", r);
  }
  const auto make_action = [&](XrAction& action, XrActionType type, const char* name,
                               const char* localized, const XrPath* subactions,
                               std::uint32_t subaction_count) -> Status {
    XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
    info.actionType = type;
    std::strcpy(info.actionName, name);
    std::strcpy(info.localizedActionName, localized);
    info.countSubactionPaths = subaction_count;
    info.subactionPaths = subactions;
    if (const XrResult r = xrCreateAction(s->action_set, &info, &action); XR_FAILED(r))
      return s->fail("xrCreateAction", r);
    return {};
  };
  const XrPath* hands = s->hand_paths.data();
  for (const Status& made :
       {make_action(s->grip_action, XR_ACTION_TYPE_POSE_INPUT, "hand_grip", "Hand grip", hands, 2),
        make_action(s->aim_action, XR_ACTION_TYPE_POSE_INPUT, "hand_aim", "Pointing", hands, 2),
        make_action(s->select_action, XR_ACTION_TYPE_BOOLEAN_INPUT, "select", "Select answer",
                    hands, 2),
        make_action(s->haptic_action, XR_ACTION_TYPE_VIBRATION_OUTPUT, "target_reached",
                    "Target reached", hands, 2)}) {
    if (!made)
      return Error{made.error()};
  }
  for (const Profile& profile : kProfiles) {
    std::vector<XrActionSuggestedBinding> bindings;
    for (int h = 0; h < tracking::kHandCount; ++h) {
      const std::string hand = kHandPaths[static_cast<std::size_t>(h)];
      for (const auto& [action, input] :
           {std::pair{s->grip_action, "input/grip/pose"},
            std::pair{s->aim_action, "input/aim/pose"}, std::pair{s->select_action, profile.select},
            std::pair{s->haptic_action, "output/haptic"}}) {
        XrPath path = XR_NULL_PATH;
        if (const XrResult r = xrStringToPath(s->instance, (hand + "/" + input).c_str(), &path);
            XR_FAILED(r))
          return s->fail("xrStringToPath", r);
        bindings.push_back({action, path});
      }
    }
    XrPath profile_path = XR_NULL_PATH;
    if (const XrResult r = xrStringToPath(s->instance, profile.path, &profile_path); XR_FAILED(r))
      return s->fail("xrStringToPath", r);
    XrInteractionProfileSuggestedBinding suggested{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
    suggested.interactionProfile = profile_path;
    suggested.countSuggestedBindings = static_cast<std::uint32_t>(bindings.size());
    suggested.suggestedBindings = bindings.data();
    if (const XrResult r = xrSuggestInteractionProfileBindings(s->instance, &suggested);
        XR_FAILED(r))
      return s->fail(
          (std::string("xrSuggestInteractionProfileBindings(") + profile.path + ")").c_str(), r);
  }
  if (trackers) {
    for (int role = 0; role < tracking::kTrackerRoleCount; ++role) {
      const std::string path =
          std::string("/user/vive_tracker_htcx/role/") +
          tracking::tracker_role_name(static_cast<tracking::TrackerRole>(role));
      if (const XrResult r = xrStringToPath(s->instance, path.c_str(),
                                            &s->tracker_paths[static_cast<std::size_t>(role)]);
          XR_FAILED(r))
        return s->fail("xrStringToPath", r);
    }
    if (Status made =
            make_action(s->tracker_action, XR_ACTION_TYPE_POSE_INPUT, "body_tracker",
                        "Body trackers", s->tracker_paths.data(), tracking::kTrackerRoleCount);
        !made)
      return Error{made.error()};
    std::vector<XrActionSuggestedBinding> bindings;
    for (int role = 0; role < tracking::kTrackerRoleCount; ++role) {
      const std::string path =
          std::string("/user/vive_tracker_htcx/role/") +
          tracking::tracker_role_name(static_cast<tracking::TrackerRole>(role)) +
          "/input/grip/pose";
      XrPath binding_path = XR_NULL_PATH;
      if (const XrResult r = xrStringToPath(s->instance, path.c_str(), &binding_path); XR_FAILED(r))
        return s->fail("xrStringToPath", r);
      bindings.push_back({s->tracker_action, binding_path});
    }
    XrPath profile_path = XR_NULL_PATH;
    if (const XrResult r = xrStringToPath(
            s->instance, "/interaction_profiles/htc/vive_tracker_htcx", &profile_path);
        XR_FAILED(r))
      return s->fail("xrStringToPath", r);
    XrInteractionProfileSuggestedBinding suggested{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
    suggested.interactionProfile = profile_path;
    suggested.countSuggestedBindings = static_cast<std::uint32_t>(bindings.size());
    suggested.suggestedBindings = bindings.data();
    if (const XrResult r = xrSuggestInteractionProfileBindings(s->instance, &suggested);
        XR_FAILED(r))
      return s->fail("xrSuggestInteractionProfileBindings(vive_tracker_htcx)", r);
  }
  XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  attach.countActionSets = 1;
  attach.actionSets = &s->action_set;
  if (const XrResult r = xrAttachSessionActionSets(s->session, &attach); XR_FAILED(r))
    return s->fail("xrAttachSessionActionSets", r);
  const auto action_space = [&](XrAction action, XrPath subaction, XrSpace& space) -> Status {
    XrActionSpaceCreateInfo info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
    info.action = action;
    info.subactionPath = subaction;
    info.poseInActionSpace.orientation.w = 1.0f;
    if (const XrResult r = xrCreateActionSpace(s->session, &info, &space); XR_FAILED(r))
      return s->fail("xrCreateActionSpace", r);
    return {};
  };
  for (std::size_t h = 0; h < tracking::kHandCount; ++h) {
    if (Status made = action_space(s->grip_action, s->hand_paths[h], s->grip_spaces[h]); !made)
      return Error{made.error()};
    if (Status made = action_space(s->aim_action, s->hand_paths[h], s->aim_spaces[h]); !made)
      return Error{made.error()};
  }
  if (trackers) {
    for (std::size_t role = 0; role < tracking::kTrackerRoleCount; ++role) {
      if (Status made =
              action_space(s->tracker_action, s->tracker_paths[role], s->tracker_spaces[role]);
          !made)
        return Error{made.error()};
    }
  }

  if (hand_tracking && hand_properties.supportsHandTracking) {
    PFN_xrCreateHandTrackerEXT create_tracker = nullptr;
    if (XR_FAILED(xrGetInstanceProcAddr(s->instance, "xrCreateHandTrackerEXT",
                                        reinterpret_cast<PFN_xrVoidFunction*>(&create_tracker))) ||
        XR_FAILED(xrGetInstanceProcAddr(
            s->instance, "xrDestroyHandTrackerEXT",
            reinterpret_cast<PFN_xrVoidFunction*>(&s->destroy_hand_tracker))) ||
        XR_FAILED(
            xrGetInstanceProcAddr(s->instance, "xrLocateHandJointsEXT",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&s->locate_hand_joints))))
      return make_error("OpenXR: the runtime lists XR_EXT_hand_tracking without its functions");
    for (int h = 0; h < tracking::kHandCount; ++h) {
      XrHandTrackerCreateInfoEXT info{XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT};
      info.hand = h == tracking::kLeft ? XR_HAND_LEFT_EXT : XR_HAND_RIGHT_EXT;
      info.handJointSet = XR_HAND_JOINT_SET_DEFAULT_EXT;
      if (const XrResult r =
              create_tracker(s->session, &info, &s->hand_trackers[static_cast<std::size_t>(h)]);
          XR_FAILED(r))
        return s->fail("xrCreateHandTrackerEXT", r);
    }
  }
  if (patient) {
    if (const XrResult r =
            xrGetInstanceProcAddr(s->instance, "xrSetSimulatedPatientSceneEGOREACH",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&s->set_patient_scene));
        XR_FAILED(r))
      return s->fail("xrGetInstanceProcAddr(xrSetSimulatedPatientSceneEGOREACH)", r);
  }

  std::string format_name = "none (headless)";
  if (!s->headless) {
    std::uint32_t format_count = 0;
    if (const XrResult r = xrEnumerateSwapchainFormats(s->session, 0, &format_count, nullptr);
        XR_FAILED(r))
      return s->fail("xrEnumerateSwapchainFormats", r);
    std::vector<std::int64_t> formats(format_count);
    if (const XrResult r =
            xrEnumerateSwapchainFormats(s->session, format_count, &format_count, formats.data());
        XR_FAILED(r))
      return s->fail("xrEnumerateSwapchainFormats", r);
    const std::optional<ColourFormat> format = choose_colour_format(formats);
    if (!format) {
      return make_error(
          "OpenXR: the runtime lists no swapchain format EgoReach can render to "
          "(GL_SRGB8_ALPHA8, GL_RGBA16F, GL_RGB10_A2 or GL_RGBA8)");
    }
    format_name = format->name;
    for (std::size_t i = 0; i < 2; ++i) {
      State::Eye& eye = s->eyes[i];
      eye.width = static_cast<std::int32_t>(view_configs[i].recommendedImageRectWidth);
      eye.height = static_cast<std::int32_t>(view_configs[i].recommendedImageRectHeight);
      XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
      info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT;
      info.format = format->gl_internal_format;
      info.sampleCount = 1;
      info.width = view_configs[i].recommendedImageRectWidth;
      info.height = view_configs[i].recommendedImageRectHeight;
      info.faceCount = 1;
      info.arraySize = 1;
      info.mipCount = 1;
      if (const XrResult r = xrCreateSwapchain(s->session, &info, &eye.swapchain); XR_FAILED(r))
        return s->fail("xrCreateSwapchain", r);
      std::uint32_t image_count = 0;
      if (const XrResult r = xrEnumerateSwapchainImages(eye.swapchain, 0, &image_count, nullptr);
          XR_FAILED(r))
        return s->fail("xrEnumerateSwapchainImages", r);
      eye.images.assign(image_count, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
      if (const XrResult r = xrEnumerateSwapchainImages(
              eye.swapchain, image_count, &image_count,
              reinterpret_cast<XrSwapchainImageBaseHeader*>(eye.images.data()));
          XR_FAILED(r))
        return s->fail("xrEnumerateSwapchainImages", r);
      glGenFramebuffers(1, &eye.framebuffer);
      glGenRenderbuffers(1, &eye.depth);
      glBindRenderbuffer(GL_RENDERBUFFER, eye.depth);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, eye.width, eye.height);
      glBindRenderbuffer(GL_RENDERBUFFER, 0);
      glBindFramebuffer(GL_FRAMEBUFFER, eye.framebuffer);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, eye.depth);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
  }
  for (XrView& v : s->views)
    v = {XR_TYPE_VIEW};

  s->description = std::string("OpenXR runtime '") + runtime.runtimeName + "' " +
                   std::to_string(XR_VERSION_MAJOR(runtime.runtimeVersion)) + "." +
                   std::to_string(XR_VERSION_MINOR(runtime.runtimeVersion)) + "." +
                   std::to_string(XR_VERSION_PATCH(runtime.runtimeVersion)) + ", system '" +
                   system.systemName + "', eyes " +
                   (s->headless ? std::string("not rendered (headless)")
                                : std::to_string(s->eyes[0].width) + "x" +
                                      std::to_string(s->eyes[0].height) + " " + format_name) +
                   ", world " + (stage ? "STAGE" : "LOCAL") +
                   (s->hand_trackers[0] != XR_NULL_HANDLE ? ", hand tracking" : "") +
                   (trackers ? ", Vive trackers" : "") + (patient ? ", simulated patient" : "");
  return std::unique_ptr<HeadsetSession>(new HeadsetSession(std::move(s)));
}

Result<double> HeadsetSession::begin_frame() {
  State& s = *state_;
  const auto since = std::chrono::steady_clock::now();
  for (;;) {
    s.poll_events();
    if (s.lifecycle.stopped())
      return make_error(s.lifecycle.stop_reason());
    if (s.lifecycle.running())
      break;
    if (!s.waiting_told && std::chrono::steady_clock::now() - since > std::chrono::seconds(5)) {
      std::fprintf(stderr, "egoreach-play: waiting for the headset (session %s): put it on\n",
                   session_state_name(s.lifecycle.state()));
      s.waiting_told = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  s.frame = {XR_TYPE_FRAME_STATE};
  XrFrameWaitInfo wait{XR_TYPE_FRAME_WAIT_INFO};
  if (const XrResult r = xrWaitFrame(s.session, &wait, &s.frame); XR_FAILED(r))
    return s.stop("xrWaitFrame", r);
  XrFrameBeginInfo begin{XR_TYPE_FRAME_BEGIN_INFO};
  if (const XrResult r = xrBeginFrame(s.session, &begin); XR_FAILED(r))
    return s.stop("xrBeginFrame", r);
  s.frame_begun = true;
  s.views_located = false;
  if (!s.headless && s.frame.shouldRender) {
    XrViewLocateInfo locate{XR_TYPE_VIEW_LOCATE_INFO};
    locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    locate.displayTime = s.frame.predictedDisplayTime;
    locate.space = s.world;
    XrViewState view_state{XR_TYPE_VIEW_STATE};
    std::uint32_t count = 0;
    if (const XrResult r =
            xrLocateViews(s.session, &locate, &view_state, 2, &count, s.views.data());
        XR_FAILED(r))
      return s.stop("xrLocateViews", r);
    const XrViewStateFlags needed =
        XR_VIEW_STATE_POSITION_VALID_BIT | XR_VIEW_STATE_ORIENTATION_VALID_BIT;
    s.views_located = count == 2 && (view_state.viewStateFlags & needed) == needed;
  }
  if (!s.first_display_time)
    s.first_display_time = s.frame.predictedDisplayTime;
  double time_s = static_cast<double>(s.frame.predictedDisplayTime - *s.first_display_time) * 1e-9;
  time_s = std::max(time_s, s.last_time_s + 1e-6);  // strictly increasing, whatever the runtime
  s.last_time_s = time_s;
  return time_s;
}

Status HeadsetSession::end_frame(render::Renderer* renderer) {
  State& s = *state_;
  if (!s.frame_begun)
    return {};
  s.frame_begun = false;
  const bool show = renderer != nullptr && !s.headless && s.frame.shouldRender && s.views_located;
  if (show) {
    for (std::size_t i = 0; i < 2; ++i) {
      State::Eye& eye = s.eyes[i];
      std::uint32_t index = 0;
      XrSwapchainImageAcquireInfo acquire{XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO};
      if (const XrResult r = xrAcquireSwapchainImage(eye.swapchain, &acquire, &index); XR_FAILED(r))
        return s.stop("the headset's swapchain failed: xrAcquireSwapchainImage", r);
      XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
      wait.timeout = XR_INFINITE_DURATION;
      if (const XrResult r = xrWaitSwapchainImage(eye.swapchain, &wait); XR_FAILED(r))
        return s.stop("the headset's swapchain failed: xrWaitSwapchainImage", r);
      glBindFramebuffer(GL_FRAMEBUFFER, eye.framebuffer);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                             eye.images[index].image, 0);
      const XrView& v = s.views[i];
      const render::Camera camera = render::camera_from_pose(
          to_glm(v.pose.position), glm::normalize(to_glm(v.pose.orientation)),
          render::projection_from_fov(v.fov.angleLeft, v.fov.angleRight, v.fov.angleUp,
                                      v.fov.angleDown));
      renderer->draw(eye.framebuffer, camera, {0, 0, eye.width, eye.height},
                     render::ColourEncoding::kLinear);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      XrSwapchainImageReleaseInfo release{XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO};
      if (const XrResult r = xrReleaseSwapchainImage(eye.swapchain, &release); XR_FAILED(r))
        return s.stop("the headset's swapchain failed: xrReleaseSwapchainImage", r);
      XrCompositionLayerProjectionView& pv = s.projection_views[i];
      pv = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
      pv.pose = v.pose;
      pv.fov = v.fov;
      pv.subImage.swapchain = eye.swapchain;
      pv.subImage.imageRect = {{0, 0}, {eye.width, eye.height}};
      pv.subImage.imageArrayIndex = 0;
    }
  }
  XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  layer.space = s.world;
  layer.viewCount = 2;
  layer.views = s.projection_views.data();
  const XrCompositionLayerBaseHeader* layers[] = {
      reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer)};
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.displayTime = s.frame.predictedDisplayTime;
  end.environmentBlendMode = s.blend;
  end.layerCount = show ? 1 : 0;
  end.layers = show ? layers : nullptr;
  if (const XrResult r = xrEndFrame(s.session, &end); XR_FAILED(r))
    return s.stop("xrEndFrame", r);
  return {};
}

void HeadsetSession::locate(tracking::TrackedDevices& devices) {
  State& s = *state_;
  devices = tracking::TrackedDevices{};
  select_pressed_ = {};
  if (!s.frame_begun)
    return;
  const XrTime time = s.frame.predictedDisplayTime;
  XrActiveActionSet active{s.action_set, XR_NULL_PATH};
  XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  if (const XrResult r = xrSyncActions(s.session, &sync); XR_FAILED(r)) {
    s.stop("xrSyncActions", r);
    return;
  }
  const auto locate_space = [&](XrSpace space) {
    XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
    if (space == XR_NULL_HANDLE || XR_FAILED(xrLocateSpace(space, s.world, time, &location)))
      return tracking::DevicePose{};
    return to_device(location);
  };
  devices.head = locate_space(s.view);
  for (std::size_t h = 0; h < tracking::kHandCount; ++h) {
    devices.grip[h] = locate_space(s.grip_spaces[h]);
    devices.aim[h] = locate_space(s.aim_spaces[h]);
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.action = s.select_action;
    get.subactionPath = s.hand_paths[h];
    XrActionStateBoolean select{XR_TYPE_ACTION_STATE_BOOLEAN};
    if (XR_SUCCEEDED(xrGetActionStateBoolean(s.session, &get, &select)))
      select_pressed_[h] = select.isActive && select.changedSinceLastSync && select.currentState;
  }
  for (std::size_t role = 0; role < tracking::kTrackerRoleCount; ++role)
    devices.trackers[role] = locate_space(s.tracker_spaces[role]);
  if (s.locate_hand_joints != nullptr) {
    for (std::size_t h = 0; h < tracking::kHandCount; ++h) {
      std::array<XrHandJointLocationEXT, XR_HAND_JOINT_COUNT_EXT> joints{};
      XrHandJointLocationsEXT locations{XR_TYPE_HAND_JOINT_LOCATIONS_EXT};
      locations.jointCount = XR_HAND_JOINT_COUNT_EXT;
      locations.jointLocations = joints.data();
      XrHandJointsLocateInfoEXT info{XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT};
      info.baseSpace = s.world;
      info.time = time;
      if (XR_FAILED(s.locate_hand_joints(s.hand_trackers[h], &info, &locations)) ||
          !locations.isActive)
        continue;
      tracking::HandJoints& out = devices.hands[h];
      out.valid = true;
      for (std::size_t j = 0; j < tracking::kHandJointCount; ++j) {
        XrSpaceLocation as_space{XR_TYPE_SPACE_LOCATION};
        as_space.locationFlags = joints[j].locationFlags;
        as_space.pose = joints[j].pose;
        out.joints[j] = to_device(as_space);
        out.radii_m[j] = joints[j].radius;
      }
    }
  }
}

void HeadsetSession::pulse(int hand) {
  State& s = *state_;
  if (!s.lifecycle.running())
    return;
  XrHapticActionInfo info{XR_TYPE_HAPTIC_ACTION_INFO};
  info.action = s.haptic_action;
  info.subactionPath = s.hand_paths[static_cast<std::size_t>(hand)];
  XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
  vibration.duration = 40'000'000;  // 40 ms: a tap, felt without distracting from the reach
  vibration.frequency = XR_FREQUENCY_UNSPECIFIED;
  vibration.amplitude = 0.6f;
  (void)xrApplyHapticFeedback(s.session, &info,
                              reinterpret_cast<const XrHapticBaseHeader*>(&vibration));
}

bool HeadsetSession::has_simulated_patient() const {
  return state_->set_patient_scene != nullptr;
}

void HeadsetSession::show_patient_scene(const PatientScene& scene) {
  State& s = *state_;
  if (s.set_patient_scene == nullptr || !s.frame_begun)
    return;
  XrSimulatedPatientSceneEGOREACH out{XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH};
  out.space = s.world;
  out.time = s.frame.predictedDisplayTime;
  out.reachingHand = s.hand_paths[static_cast<std::size_t>(scene.reaching_hand)];
  out.targetActive = scene.target_active ? XR_TRUE : XR_FALSE;
  out.targetSerial = scene.target_serial;
  out.targetPosition = to_xr(scene.target_world_m);
  out.targetRadius = scene.target_radius_m;
  out.targetOnBody = scene.target_on_body ? XR_TRUE : XR_FALSE;
  out.targetHeld = scene.target_held ? XR_TRUE : XR_FALSE;
  out.displayedHandValid = XR_TRUE;
  out.displayedHandPosition = to_xr(scene.displayed_palm_world_m);
  out.questionActive = scene.question_active ? XR_TRUE : XR_FALSE;
  out.questionSerial = scene.question_serial;
  out.questionGainDb = scene.question_gain_db;
  out.answerButtonsValid = scene.answer_buttons_world_m ? XR_TRUE : XR_FALSE;
  if (scene.answer_buttons_world_m) {
    out.yesButtonPosition = to_xr((*scene.answer_buttons_world_m)[0]);
    out.noButtonPosition = to_xr((*scene.answer_buttons_world_m)[1]);
  }
  XrSimulatedPatientFormEGOREACH form{XR_TYPE_SIMULATED_PATIENT_FORM_EGOREACH};
  if (scene.form &&
      scene.form->buttons_world_m.size() <= XR_SIMULATED_PATIENT_MAX_FORM_BUTTONS_EGOREACH) {
    form.formSerial = scene.form->serial;
    form.buttonCount = static_cast<std::uint32_t>(scene.form->buttons_world_m.size());
    for (std::size_t b = 0; b < scene.form->buttons_world_m.size(); ++b)
      form.buttonPositions[b] = to_xr(scene.form->buttons_world_m[b]);
    form.selectedButton = scene.form->selected;
    out.next = &form;
  }
  if (const XrResult r = s.set_patient_scene(s.session, &out); XR_FAILED(r))
    s.stop("xrSetSimulatedPatientSceneEGOREACH", r);
}

std::optional<std::string> HeadsetSession::interruption() const {
  if (state_->lifecycle.interrupted())
    return state_->lifecycle.stop_reason();
  return std::nullopt;
}

void HeadsetSession::exit(double timeout_s) {
  State& s = *state_;
  if (s.lifecycle.stopped())
    return;
  if (s.frame_begun)
    (void)end_frame(nullptr);
  s.lifecycle.on_exit_requested();
  if (!s.lifecycle.running())
    return;  // never began, or ended: nothing to take down
  if (const XrResult r = xrRequestExitSession(s.session); XR_FAILED(r)) {
    s.stop("xrRequestExitSession", r);
    return;
  }
  // Frames go on (empty) until the runtime has taken the session through STOPPING to
  // EXITING: a runtime may move its states on frame boundaries.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::microseconds(static_cast<long long>(timeout_s * 1e6));
  while (!s.lifecycle.stopped() && std::chrono::steady_clock::now() < deadline) {
    s.poll_events();
    if (s.lifecycle.stopped())
      break;
    if (s.lifecycle.running()) {
      XrFrameWaitInfo wait{XR_TYPE_FRAME_WAIT_INFO};
      XrFrameState frame{XR_TYPE_FRAME_STATE};
      XrFrameBeginInfo begin{XR_TYPE_FRAME_BEGIN_INFO};
      XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
      if (XR_FAILED(xrWaitFrame(s.session, &wait, &frame)) ||
          XR_FAILED(xrBeginFrame(s.session, &begin)))
        break;
      end.displayTime = frame.predictedDisplayTime;
      end.environmentBlendMode = s.blend;
      if (XR_FAILED(xrEndFrame(s.session, &end)))
        break;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
}

const std::string& HeadsetSession::description() const {
  return state_->description;
}

}  // namespace egoreach::xr
