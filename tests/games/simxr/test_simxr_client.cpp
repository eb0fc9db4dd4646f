// The simulated runtime through Debian's OpenXR loader, driven by a client of the test's own:
// every part in order (instance, system, headless and OpenGL sessions and their states,
// actions for the usual profiles, swapchains of real textures, frames, dumps, haptics, the
// scripted patient, BVH replay, Vive trackers and hand tracking) and in misuse, which must return
// the error codes the specification gives. Runs under xvfb-run; the well-behaved runs go through
// the Khronos core validation layer, which must report nothing.
#include <QtTest>

#include <dlfcn.h>

#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>

#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/simxr/simulated_patient_ext.h"
#include "gl_test_context.h"
#include "xr_test_client.h"

using namespace egoreach;
using namespace egoreach::test;

namespace {

#define XR_EXPECT(call, expected)                                    \
  do {                                                               \
    const XrResult xr_expect_result_ = (call);                       \
    if (xr_expect_result_ != (expected))                             \
      QFAIL(qPrintable(QString("%1 gave %2, expected %3")            \
                           .arg(#call)                               \
                           .arg(static_cast<int>(xr_expect_result_)) \
                           .arg(static_cast<int>(expected))));       \
  } while (false)

constexpr const char* kValidationLayer = "XR_APILAYER_LUNARG_core_validation";

const std::string kMocap = std::string(EGOREACH_MOCAP_DIR) + "/source_animation-boca.bvh";

// The validation layer creates this file with its first message (the_validation_layer_
// reports_to_its_file shows that it does): absent or empty, nothing was reported.
QString validation_messages(const QString& file) {
  QFile log(file);
  if (!log.open(QIODevice::ReadOnly))
    return {};
  return QString::fromLocal8Bit(log.readAll()).trimmed();
}

struct Actions {
  XrActionSet set = XR_NULL_HANDLE;
  XrAction select = XR_NULL_HANDLE, value = XR_NULL_HANDLE, grip = XR_NULL_HANDLE,
           aim = XR_NULL_HANDLE, haptic = XR_NULL_HANDLE;
  XrPath hands[2] = {XR_NULL_PATH, XR_NULL_PATH};
};

XrAction make_action(XrActionSet set, const char* name, XrActionType type, const XrPath* hands) {
  XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
  std::strcpy(info.actionName, name);
  std::strcpy(info.localizedActionName, name);
  info.actionType = type;
  info.countSubactionPaths = 2;
  info.subactionPaths = hands;
  XrAction action = XR_NULL_HANDLE;
  return XR_SUCCEEDED(xrCreateAction(set, &info, &action)) ? action : XR_NULL_HANDLE;
}

// An action set with select, a float, grip and aim poses and haptics on both hands, bound
// on the Khronos simple controller and Oculus Touch.
Actions make_actions(XrInstance instance) {
  Actions a;
  a.hands[0] = path(instance, "/user/hand/left");
  a.hands[1] = path(instance, "/user/hand/right");
  XrActionSetCreateInfo info{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::strcpy(info.actionSetName, "play");
  std::strcpy(info.localizedActionSetName, "Play");
  xrCreateActionSet(instance, &info, &a.set);
  a.select = make_action(a.set, "select", XR_ACTION_TYPE_BOOLEAN_INPUT, a.hands);
  a.value = make_action(a.set, "trigger", XR_ACTION_TYPE_FLOAT_INPUT, a.hands);
  a.grip = make_action(a.set, "grip", XR_ACTION_TYPE_POSE_INPUT, a.hands);
  a.aim = make_action(a.set, "aim", XR_ACTION_TYPE_POSE_INPUT, a.hands);
  a.haptic = make_action(a.set, "haptic", XR_ACTION_TYPE_VIBRATION_OUTPUT, a.hands);
  return a;
}

XrResult suggest(XrInstance instance, const char* profile,
                 const std::vector<std::pair<XrAction, const char*>>& bindings) {
  std::vector<XrActionSuggestedBinding> list;
  for (const auto& [action, binding] : bindings)
    list.push_back({action, path(instance, binding)});
  XrInteractionProfileSuggestedBinding info{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
  info.interactionProfile = path(instance, profile);
  info.countSuggestedBindings = static_cast<uint32_t>(list.size());
  info.suggestedBindings = list.data();
  return xrSuggestInteractionProfileBindings(instance, &info);
}

XrResult suggest_usual(XrInstance instance, const Actions& a) {
  const XrResult simple = suggest(instance, "/interaction_profiles/khr/simple_controller",
                                  {{a.select, "/user/hand/left/input/select/click"},
                                   {a.select, "/user/hand/right/input/select/click"},
                                   {a.grip, "/user/hand/left/input/grip/pose"},
                                   {a.grip, "/user/hand/right/input/grip/pose"},
                                   {a.aim, "/user/hand/left/input/aim/pose"},
                                   {a.aim, "/user/hand/right/input/aim/pose"},
                                   {a.haptic, "/user/hand/left/output/haptic"},
                                   {a.haptic, "/user/hand/right/output/haptic"}});
  if (XR_FAILED(simple))
    return simple;
  return suggest(instance, "/interaction_profiles/oculus/touch_controller",
                 {{a.select, "/user/hand/left/input/trigger/value"},
                  {a.select, "/user/hand/right/input/trigger/value"},
                  {a.value, "/user/hand/right/input/trigger"},
                  {a.grip, "/user/hand/left/input/grip/pose"},
                  {a.grip, "/user/hand/right/input/grip/pose"},
                  {a.aim, "/user/hand/left/input/aim/pose"},
                  {a.aim, "/user/hand/right/input/aim/pose"},
                  {a.haptic, "/user/hand/left/output/haptic"},
                  {a.haptic, "/user/hand/right/output/haptic"}});
}

XrResult attach(XrSession session, const Actions& a) {
  XrSessionActionSetsAttachInfo info{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  info.countActionSets = 1;
  info.actionSets = &a.set;
  return xrAttachSessionActionSets(session, &info);
}

XrResult sync(XrSession session, XrActionSet set) {
  XrActiveActionSet active{set, XR_NULL_PATH};
  XrActionsSyncInfo info{XR_TYPE_ACTIONS_SYNC_INFO};
  info.countActiveActionSets = 1;
  info.activeActionSets = &active;
  return xrSyncActions(session, &info);
}

XrSpace action_space(XrSession session, XrAction action, XrPath hand) {
  XrActionSpaceCreateInfo info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
  info.action = action;
  info.subactionPath = hand;
  info.poseInActionSpace.orientation.w = 1.0f;
  XrSpace space = XR_NULL_HANDLE;
  return XR_SUCCEEDED(xrCreateActionSpace(session, &info, &space)) ? space : XR_NULL_HANDLE;
}

XrSpace reference_space(XrSession session, XrReferenceSpaceType type) {
  XrReferenceSpaceCreateInfo info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  info.referenceSpaceType = type;
  info.poseInReferenceSpace.orientation.w = 1.0f;
  XrSpace space = XR_NULL_HANDLE;
  return XR_SUCCEEDED(xrCreateReferenceSpace(session, &info, &space)) ? space : XR_NULL_HANDLE;
}

// The pose of `space` in `base`; nullopt when not located.
std::optional<XrPosef> locate(XrSpace space, XrSpace base, XrTime time) {
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  if (XR_FAILED(xrLocateSpace(space, base, time, &location)))
    return std::nullopt;
  const XrSpaceLocationFlags both =
      XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
  if ((location.locationFlags & both) != both)
    return std::nullopt;
  return location.pose;
}

glm::vec3 position(const XrPosef& p) {
  return {p.position.x, p.position.y, p.position.z};
}
glm::quat orientation(const XrPosef& p) {
  return {p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z};
}
float angle_between(glm::quat a, glm::quat b) {
  return 2.0f * std::acos(std::min(1.0f, std::fabs(glm::dot(a, b))));
}

// Begins a headless session (waiting for READY unless already polled) and runs frames until
// it is FOCUSED.
bool begin_and_focus(XrInstance instance, XrSession session, bool ready_polled = false) {
  if (!ready_polled && !wait_for_state(instance, session, XR_SESSION_STATE_READY, false))
    return false;
  XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
  begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  if (XR_FAILED(xrBeginSession(session, &begin)))
    return false;
  return wait_for_state(instance, session, XR_SESSION_STATE_FOCUSED, true);
}

}  // namespace

class TestSimxrClient : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    setenv("XR_RUNTIME_JSON", EGOREACH_SIMXR_MANIFEST, 1);
    setenv("EGOREACH_SIMXR_QUIET", "1", 1);  // misuse is on purpose here
    // This client asks for no calibration: the patient plays (or the recording replays) from
    // the first frame.
    setenv("EGOREACH_SIMXR_CALIBRATION", "0", 1);
    unsetenv("XR_ENABLE_API_LAYERS");
  }

  // A failed test returns early: its instance must not block the next test's.
  void cleanup() {
    if (QTest::currentTestFailed())
      destroy_last_instance();
  }

  void the_library_exports_only_the_negotiation() {
    void* library = dlopen(EGOREACH_SIMXR_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    QVERIFY2(library != nullptr, dlerror());
    QVERIFY(dlsym(library, "xrNegotiateLoaderRuntimeInterface") != nullptr);
    for (const char* name :
         {"xrGetInstanceProcAddr", "xrCreateInstance", "xrWaitFrame", "xrEndFrame", "glBindBuffer"})
      QVERIFY2(dlsym(library, name) == nullptr, name);
    dlclose(library);
  }

  void instance_system_strings_and_paths() {
    // Extensions, by the two-call idiom.
    uint32_t count = 0;
    XR_EXPECT(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr), XR_SUCCESS);
    QVERIFY(count >= 4);
    std::vector<XrExtensionProperties> extensions(count, {XR_TYPE_EXTENSION_PROPERTIES});
    XR_EXPECT(xrEnumerateInstanceExtensionProperties(nullptr, 1, &count, extensions.data()),
              XR_ERROR_SIZE_INSUFFICIENT);
    XR_EXPECT(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, extensions.data()),
              XR_SUCCESS);
    QStringList names;
    for (const auto& e : extensions)
      names << e.extensionName;
    for (const char* wanted : {"XR_KHR_opengl_enable", "XR_MND_headless",
                               "XR_KHR_composition_layer_depth", "XR_EGOREACH_simulated_patient"})
      QVERIFY2(names.contains(wanted), wanted);

    XrResult result = XR_SUCCESS;
    QVERIFY(create_instance({"XR_KHR_not_an_extension"}, &result) == XR_NULL_HANDLE);
    QCOMPARE(result, XR_ERROR_EXTENSION_NOT_PRESENT);
    {
      ScopedEnvironment env({{"EGOREACH_SIMXR_FRAMES", "many"}});
      QVERIFY(create_instance({}, &result) == XR_NULL_HANDLE);
      QCOMPARE(result, XR_ERROR_INITIALIZATION_FAILED);
    }
    {
      ScopedEnvironment env({{"EGOREACH_SIMXR_MOTION", "/nonexistent/motion.bvh"}});
      QVERIFY(create_instance({}, &result) == XR_NULL_HANDLE);
      QCOMPARE(result, XR_ERROR_INITIALIZATION_FAILED);
    }
    XrInstance instance = create_instance({"XR_MND_headless"}, &result);
    QVERIFY2(instance != XR_NULL_HANDLE, qPrintable(QString::number(result)));
    QVERIFY(create_instance({}, &result) == XR_NULL_HANDLE);  // one at a time
    QCOMPARE(result, XR_ERROR_LIMIT_REACHED);

    XrInstanceProperties properties{XR_TYPE_INSTANCE_PROPERTIES};
    XR_EXPECT(xrGetInstanceProperties(instance, &properties), XR_SUCCESS);
    QCOMPARE(QString(properties.runtimeName), QString("EgoReach simulated runtime"));
    XrInstanceProperties wrong{XR_TYPE_SYSTEM_PROPERTIES};
    XR_EXPECT(xrGetInstanceProperties(instance, &wrong), XR_ERROR_VALIDATION_FAILURE);

    // The system: a stereo HMD only.
    XrSystemGetInfo get{XR_TYPE_SYSTEM_GET_INFO};
    get.formFactor = XR_FORM_FACTOR_HANDHELD_DISPLAY;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    XR_EXPECT(xrGetSystem(instance, &get, &system), XR_ERROR_FORM_FACTOR_UNSUPPORTED);
    get.type = XR_TYPE_SESSION_CREATE_INFO;
    XR_EXPECT(xrGetSystem(instance, &get, &system), XR_ERROR_VALIDATION_FAILURE);
    system = hmd_system(instance);
    QVERIFY(system != XR_NULL_SYSTEM_ID);
    XrSystemProperties sp{XR_TYPE_SYSTEM_PROPERTIES};
    XR_EXPECT(xrGetSystemProperties(instance, system + 1, &sp), XR_ERROR_SYSTEM_INVALID);
    XR_EXPECT(xrGetSystemProperties(instance, system, &sp), XR_SUCCESS);
    QVERIFY(sp.trackingProperties.positionTracking == XR_TRUE);
    XR_EXPECT(xrEnumerateViewConfigurationViews(
                  instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO, 0, &count, nullptr),
              XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED);
    std::vector<XrViewConfigurationView> views(2, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
    XR_EXPECT(
        xrEnumerateViewConfigurationViews(
            instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 1, &count, views.data()),
        XR_ERROR_SIZE_INSUFFICIENT);
    QCOMPARE(count, 2u);
    views[1].type = XR_TYPE_VIEW;
    XR_EXPECT(
        xrEnumerateViewConfigurationViews(
            instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &count, views.data()),
        XR_ERROR_VALIDATION_FAILURE);
    views[1].type = XR_TYPE_VIEW_CONFIGURATION_VIEW;
    XR_EXPECT(
        xrEnumerateViewConfigurationViews(
            instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &count, views.data()),
        XR_SUCCESS);
    QVERIFY(views[0].recommendedImageRectWidth > 0 &&
            views[1].recommendedSwapchainSampleCount == 1);
    XrEnvironmentBlendMode mode{};
    XR_EXPECT(xrEnumerateEnvironmentBlendModes(
                  instance, system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 1, &count, &mode),
              XR_SUCCESS);
    QCOMPARE(mode, XR_ENVIRONMENT_BLEND_MODE_OPAQUE);

    // Strings.
    QCOMPARE(result_string(instance, XR_ERROR_SESSION_NOT_RUNNING),
             std::string("XR_ERROR_SESSION_NOT_RUNNING"));
    QCOMPARE(result_string(instance, static_cast<XrResult>(-987654)),
             std::string("XR_UNKNOWN_FAILURE_-987654"));
    char type_name[XR_MAX_STRUCTURE_NAME_SIZE] = {};
    XR_EXPECT(xrStructureTypeToString(instance, XR_TYPE_FRAME_END_INFO, type_name), XR_SUCCESS);
    QCOMPARE(QString(type_name), QString("XR_TYPE_FRAME_END_INFO"));

    // Paths: well formed only; the same atom for the same string; unknown atoms refused.
    XrPath p = XR_NULL_PATH;
    for (const char* bad : {"", "user/hand", "/user/Hand", "/user//hand", "/user/hand/",
                            "/user/../x", "/user/./x", "/us er"})
      XR_EXPECT(xrStringToPath(instance, bad, &p), XR_ERROR_PATH_FORMAT_INVALID);
    const XrPath right = path(instance, "/user/hand/right");
    QVERIFY(right != XR_NULL_PATH);
    QCOMPARE(path(instance, "/user/hand/right"), right);
    char text[64] = {};
    XR_EXPECT(xrPathToString(instance, right, 4, &count, text), XR_ERROR_SIZE_INSUFFICIENT);
    QCOMPARE(count, 17u);
    XR_EXPECT(xrPathToString(instance, right, sizeof text, &count, text), XR_SUCCESS);
    QCOMPARE(QString(text), QString("/user/hand/right"));
    XR_EXPECT(xrPathToString(instance, right + 1000, sizeof text, &count, text),
              XR_ERROR_PATH_INVALID);

    // Functions: extension functions only when enabled; unknown names unsupported.
    PFN_xrVoidFunction f = nullptr;
    XR_EXPECT(xrGetInstanceProcAddr(instance, "xrNotAFunction", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
    XR_EXPECT(xrGetInstanceProcAddr(instance, "xrSetSimulatedPatientSceneEGOREACH", &f),
              XR_ERROR_FUNCTION_UNSUPPORTED);
    XR_EXPECT(xrGetInstanceProcAddr(instance, "xrGetOpenGLGraphicsRequirementsKHR", &f),
              XR_ERROR_FUNCTION_UNSUPPORTED);

    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
    // The runtime was unloaded with its threads joined: a new instance works.
    instance = create_instance({"XR_EGOREACH_simulated_patient"}, &result);
    QVERIFY(instance != XR_NULL_HANDLE);
    XR_EXPECT(xrGetInstanceProcAddr(instance, "xrSetSimulatedPatientSceneEGOREACH", &f),
              XR_SUCCESS);
    QVERIFY(f != nullptr);
    // No graphics binding and no XR_MND_headless: no session.
    QVERIFY(create_headless_session(instance, &result) == XR_NULL_HANDLE);
    QCOMPARE(result, XR_ERROR_GRAPHICS_DEVICE_INVALID);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
  }

  void headless_session_states_and_frames() {
    XrInstance instance = create_instance({"XR_MND_headless"});
    QVERIFY(instance != XR_NULL_HANDLE);
    XrSession session = create_headless_session(instance);
    QVERIFY(session != XR_NULL_HANDLE);
    XrResult result = XR_SUCCESS;
    QVERIFY(create_headless_session(instance, &result) == XR_NULL_HANDLE);
    QCOMPARE(result, XR_ERROR_LIMIT_REACHED);

    XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
    begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    // Not READY until the application has seen READY.
    XR_EXPECT(xrBeginSession(session, &begin), XR_ERROR_SESSION_NOT_READY);
    XR_EXPECT(xrEndSession(session), XR_ERROR_SESSION_NOT_RUNNING);
    XrFrameState frame{XR_TYPE_FRAME_STATE};
    XR_EXPECT(xrWaitFrame(session, nullptr, &frame), XR_ERROR_SESSION_NOT_RUNNING);
    XR_EXPECT(xrRequestExitSession(session), XR_ERROR_SESSION_NOT_RUNNING);
    QCOMPARE(poll_states(instance),
             (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY}));
    XrSessionBeginInfo wrong{XR_TYPE_SESSION_CREATE_INFO};
    XR_EXPECT(xrBeginSession(session, &wrong), XR_ERROR_VALIDATION_FAILURE);
    XR_EXPECT(xrBeginSession(session, &begin), XR_SUCCESS);
    XR_EXPECT(xrBeginSession(session, &begin), XR_ERROR_SESSION_RUNNING);
    // A headless session goes to FOCUSED at once and has no swapchain formats.
    QCOMPARE(poll_states(instance),
             (std::vector<XrSessionState>{XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE,
                                          XR_SESSION_STATE_FOCUSED}));
    uint32_t count = 99;
    XR_EXPECT(xrEnumerateSwapchainFormats(session, 0, &count, nullptr), XR_SUCCESS);
    QCOMPARE(count, 0u);
    XrSwapchainCreateInfo swapchain_info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    swapchain_info.format = 0x8058;  // GL_RGBA8
    swapchain_info.width = swapchain_info.height = 64;
    swapchain_info.sampleCount = swapchain_info.faceCount = swapchain_info.arraySize =
        swapchain_info.mipCount = 1;
    XrSwapchain swapchain = XR_NULL_HANDLE;
    XR_EXPECT(xrCreateSwapchain(session, &swapchain_info, &swapchain),
              XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);

    // Frames in order; out of order refused.
    XR_EXPECT(xrEndSession(session), XR_ERROR_SESSION_NOT_STOPPING);
    XR_EXPECT(xrBeginFrame(session, nullptr), XR_ERROR_CALL_ORDER_INVALID);
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    end.displayTime = 1;
    XR_EXPECT(xrEndFrame(session, &end), XR_ERROR_CALL_ORDER_INVALID);
    XrFrameState bad_state{XR_TYPE_FRAME_END_INFO};
    XR_EXPECT(xrWaitFrame(session, nullptr, &bad_state), XR_ERROR_VALIDATION_FAILURE);
    XR_EXPECT(xrWaitFrame(session, nullptr, &frame), XR_SUCCESS);
    QVERIFY(frame.shouldRender == XR_FALSE);  // headless
    XR_EXPECT(xrBeginFrame(session, nullptr), XR_SUCCESS);
    XR_EXPECT(xrWaitFrame(session, nullptr, &frame), XR_SUCCESS);
    XR_EXPECT(xrBeginFrame(session, nullptr), XR_FRAME_DISCARDED);  // the first was not ended
    end.displayTime = frame.predictedDisplayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_ADDITIVE;
    XR_EXPECT(xrEndFrame(session, &end), XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED);
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    end.displayTime = 0;
    XR_EXPECT(xrEndFrame(session, &end), XR_ERROR_TIME_INVALID);
    end.displayTime = frame.predictedDisplayTime;
    XR_EXPECT(xrEndFrame(session, &end), XR_SUCCESS);
    XR_EXPECT(xrEndFrame(session, &end), XR_ERROR_CALL_ORDER_INVALID);

    // Pacing: 30 frames take 29 periods at least; display times step by whole periods.
    const XrDuration period = frame.predictedDisplayPeriod;
    QVERIFY(std::abs(period - 11'111'111) < 1000);
    XrTime previous = frame.predictedDisplayTime;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 30; ++i) {
      XrTime t = 0;
      XR_EXPECT(headless_frame(session, &t), XR_SUCCESS);
      QVERIFY(t > previous);
      QCOMPARE((t - previous) % period, XrDuration{0});
      previous = t;
    }
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    QVERIFY2(elapsed_s >= 29 * 1e-9 * static_cast<double>(period),
             qPrintable(QString::number(elapsed_s)));

    // Spaces: unknown handles, bad poses, times.
    XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);
    XrSpace view = reference_space(session, XR_REFERENCE_SPACE_TYPE_VIEW);
    QVERIFY(stage != XR_NULL_HANDLE && view != XR_NULL_HANDLE);
    XrReferenceSpaceCreateInfo space_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    space_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_STAGE;
    space_info.poseInReferenceSpace.orientation = {0.0f, 0.0f, 0.0f, 2.0f};
    XrSpace bad_space = XR_NULL_HANDLE;
    XR_EXPECT(xrCreateReferenceSpace(session, &space_info, &bad_space), XR_ERROR_POSE_INVALID);
    space_info.poseInReferenceSpace.orientation.w = 1.0f;
    space_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_UNBOUNDED_MSFT;
    XR_EXPECT(xrCreateReferenceSpace(session, &space_info, &bad_space),
              XR_ERROR_REFERENCE_SPACE_UNSUPPORTED);
    XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
    XR_EXPECT(xrLocateSpace(view, stage, 0, &location), XR_ERROR_TIME_INVALID);
    XR_EXPECT(xrLocateSpace(view, reinterpret_cast<XrSpace>(0x1234), previous, &location),
              XR_ERROR_HANDLE_INVALID);
    const auto head = locate(view, stage, previous);
    QVERIFY(head.has_value());
    QVERIFY2(head->position.y > 1.0f && head->position.y < 1.4f,
             "the seated patient's eyes are at 1.0-1.4 m");
    XrExtent2Df bounds{};
    XR_EXPECT(xrGetReferenceSpaceBoundsRect(session, XR_REFERENCE_SPACE_TYPE_LOCAL, &bounds),
              XR_SPACE_BOUNDS_UNAVAILABLE);
    XR_EXPECT(xrGetReferenceSpaceBoundsRect(session, XR_REFERENCE_SPACE_TYPE_STAGE, &bounds),
              XR_SUCCESS);
    QVERIFY(bounds.width > 2.0f);

    // The views are the eyes, 63 mm apart along the head's X axis.
    XrViewLocateInfo locate_info{XR_TYPE_VIEW_LOCATE_INFO};
    locate_info.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    locate_info.displayTime = previous;
    locate_info.space = view;
    XrViewState view_state{XR_TYPE_VIEW_STATE};
    XrView eyes[2] = {{XR_TYPE_VIEW}, {XR_TYPE_VIEW}};
    XR_EXPECT(xrLocateViews(session, &locate_info, &view_state, 1, &count, eyes),
              XR_ERROR_SIZE_INSUFFICIENT);
    XR_EXPECT(xrLocateViews(session, &locate_info, &view_state, 2, &count, eyes), XR_SUCCESS);
    QVERIFY(std::fabs(eyes[0].pose.position.x + 0.0315f) < 1e-6f);
    QVERIFY(std::fabs(eyes[1].pose.position.x - 0.0315f) < 1e-6f);
    QVERIFY(eyes[0].fov.angleLeft < -eyes[0].fov.angleRight);  // canted outwards

    // An exit: the states step down to STOPPING, then IDLE and EXITING.
    XR_EXPECT(xrRequestExitSession(session), XR_SUCCESS);
    QCOMPARE(poll_states(instance),
             (std::vector<XrSessionState>{XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED,
                                          XR_SESSION_STATE_STOPPING}));
    XR_EXPECT(xrEndSession(session), XR_SUCCESS);
    QCOMPARE(poll_states(instance),
             (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING}));
    XR_EXPECT(xrWaitFrame(session, nullptr, &frame), XR_ERROR_SESSION_NOT_RUNNING);
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED};
    XR_EXPECT(xrPollEvent(instance, &event), XR_ERROR_VALIDATION_FAILURE);

    XR_EXPECT(xrDestroySpace(stage), XR_SUCCESS);
    XR_EXPECT(xrDestroySpace(stage), XR_ERROR_HANDLE_INVALID);
    XR_EXPECT(xrDestroySession(session), XR_SUCCESS);
    XR_EXPECT(xrBeginSession(session, &begin), XR_ERROR_HANDLE_INVALID);
    XR_EXPECT(xrLocateSpace(view, view, previous, &location), XR_ERROR_HANDLE_INVALID);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
  }

  void actions_bindings_and_haptics() {
    QTemporaryDir dir;
    const QString haptics = dir.filePath("haptics.log");
    ScopedEnvironment env({{"EGOREACH_SIMXR_HAPTICS_LOG", haptics.toStdString()}});
    XrInstance instance = create_instance({"XR_MND_headless"});
    QVERIFY(instance != XR_NULL_HANDLE);
    XrSession session = create_headless_session(instance);

    XrActionSetCreateInfo set_info{XR_TYPE_ACTION_SET_CREATE_INFO};
    std::strcpy(set_info.localizedActionSetName, "Bad");
    XrActionSet bad_set = XR_NULL_HANDLE;
    XR_EXPECT(xrCreateActionSet(instance, &set_info, &bad_set), XR_ERROR_NAME_INVALID);
    std::strcpy(set_info.actionSetName, "Bad Name");
    XR_EXPECT(xrCreateActionSet(instance, &set_info, &bad_set), XR_ERROR_PATH_FORMAT_INVALID);
    const Actions a = make_actions(instance);
    QVERIFY(a.set != XR_NULL_HANDLE && a.haptic != XR_NULL_HANDLE);
    std::strcpy(set_info.actionSetName, "play");
    XR_EXPECT(xrCreateActionSet(instance, &set_info, &bad_set), XR_ERROR_NAME_DUPLICATED);
    QVERIFY(make_action(a.set, "select", XR_ACTION_TYPE_BOOLEAN_INPUT, a.hands) == XR_NULL_HANDLE);
    XrActionCreateInfo action_info{XR_TYPE_ACTION_CREATE_INFO};
    std::strcpy(action_info.actionName, "head");
    std::strcpy(action_info.localizedActionName, "Head");
    action_info.actionType = XR_ACTION_TYPE_POSE_INPUT;
    const XrPath not_top_level = path(instance, "/user/hand/left/input");
    action_info.countSubactionPaths = 1;
    action_info.subactionPaths = &not_top_level;
    XrAction bad_action = XR_NULL_HANDLE;
    XR_EXPECT(xrCreateAction(a.set, &action_info, &bad_action), XR_ERROR_PATH_UNSUPPORTED);

    // Every profile hello_xr suggests, with its paths, is accepted; others are refused.
    XR_EXPECT(suggest_usual(instance, a), XR_SUCCESS);
    XR_EXPECT(suggest(instance, "/interaction_profiles/htc/vive_controller",
                      {{a.value, "/user/hand/left/input/squeeze/click"},
                       {a.grip, "/user/hand/right/input/grip/pose"},
                       {a.select, "/user/hand/left/input/menu/click"},
                       {a.haptic, "/user/hand/left/output/haptic"}}),
              XR_SUCCESS);
    XR_EXPECT(suggest(instance, "/interaction_profiles/valve/index_controller",
                      {{a.value, "/user/hand/left/input/squeeze/force"},
                       {a.select, "/user/hand/right/input/b/click"},
                       {a.grip, "/user/hand/left/input/grip/pose"}}),
              XR_SUCCESS);
    XR_EXPECT(suggest(instance, "/interaction_profiles/microsoft/motion_controller",
                      {{a.value, "/user/hand/left/input/squeeze/click"},
                       {a.select, "/user/hand/left/input/menu/click"},
                       {a.grip, "/user/hand/left/input/grip/pose"}}),
              XR_SUCCESS);
    XR_EXPECT(suggest(instance, "/interaction_profiles/khr/simple_controller",
                      {{a.value, "/user/hand/left/input/trigger/value"}}),
              XR_ERROR_PATH_UNSUPPORTED);
    XR_EXPECT(suggest(instance, "/interaction_profiles/oculus/touch_controller",
                      {{a.select, "/user/hand/left/input/a/click"}}),  // A is on the right
              XR_ERROR_PATH_UNSUPPORTED);
    XR_EXPECT(suggest(instance, "/interaction_profiles/acme/wand",
                      {{a.select, "/user/hand/left/input/x"}}),
              XR_ERROR_PATH_UNSUPPORTED);

    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.action = a.select;
    XrActionStateBoolean boolean{XR_TYPE_ACTION_STATE_BOOLEAN};
    XR_EXPECT(xrGetActionStateBoolean(session, &get, &boolean), XR_ERROR_ACTIONSET_NOT_ATTACHED);
    XR_EXPECT(sync(session, a.set), XR_ERROR_ACTIONSET_NOT_ATTACHED);
    XrSpace grip_right = action_space(session, a.grip, a.hands[1]);  // before attaching: allowed
    QVERIFY(grip_right != XR_NULL_HANDLE);
    XrActionSpaceCreateInfo space_info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
    space_info.action = a.select;
    space_info.poseInActionSpace.orientation.w = 1.0f;
    XrSpace bad_space = XR_NULL_HANDLE;
    XR_EXPECT(xrCreateActionSpace(session, &space_info, &bad_space), XR_ERROR_ACTION_TYPE_MISMATCH);

    XR_EXPECT(attach(session, a), XR_SUCCESS);
    XR_EXPECT(attach(session, a), XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
    QVERIFY(make_action(a.set, "late", XR_ACTION_TYPE_BOOLEAN_INPUT, a.hands) == XR_NULL_HANDLE);
    XR_EXPECT(suggest_usual(instance, a), XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
    std::vector<XrStructureType> other;
    const std::vector<XrSessionState> states = poll_states(instance, &other);
    QVERIFY(std::find(states.begin(), states.end(), XR_SESSION_STATE_READY) != states.end());
    QVERIFY(std::find(other.begin(), other.end(), XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED) !=
            other.end());
    XrInteractionProfileState profile{XR_TYPE_INTERACTION_PROFILE_STATE};
    XR_EXPECT(xrGetCurrentInteractionProfile(session, a.hands[1], &profile), XR_SUCCESS);
    QCOMPARE(profile.interactionProfile,
             path(instance, "/interaction_profiles/oculus/touch_controller"));

    // Before focus: inactive.
    XR_EXPECT(sync(session, a.set), XR_SESSION_NOT_FOCUSED);
    XR_EXPECT(xrGetActionStateBoolean(session, &get, &boolean), XR_SUCCESS);
    QVERIFY(boolean.isActive == XR_FALSE);
    QVERIFY(begin_and_focus(instance, session, true));
    XrTime now = 0;
    XR_EXPECT(headless_frame(session, &now), XR_SUCCESS);
    XR_EXPECT(sync(session, a.set), XR_SUCCESS);
    XR_EXPECT(xrGetActionStateBoolean(session, &get, &boolean), XR_SUCCESS);
    QVERIFY(boolean.isActive == XR_TRUE && boolean.currentState == XR_FALSE);
    XrActionStateFloat value{XR_TYPE_ACTION_STATE_FLOAT};
    XR_EXPECT(xrGetActionStateFloat(session, &get, &value), XR_ERROR_ACTION_TYPE_MISMATCH);
    XrActionStateBoolean wrong_state{XR_TYPE_ACTION_STATE_FLOAT};
    XR_EXPECT(xrGetActionStateBoolean(session, &get, &wrong_state), XR_ERROR_VALIDATION_FAILURE);
    get.subactionPath = path(instance, "/user/head");
    XR_EXPECT(xrGetActionStateBoolean(session, &get, &boolean), XR_ERROR_PATH_UNSUPPORTED);
    get.subactionPath = XR_NULL_PATH;
    get.action = a.value;  // bound on the right hand only (touch: /input/trigger)
    XR_EXPECT(xrGetActionStateFloat(session, &get, &value), XR_SUCCESS);
    QVERIFY(value.isActive == XR_TRUE && value.currentState == 0.0f);
    get.subactionPath = a.hands[0];
    XR_EXPECT(xrGetActionStateFloat(session, &get, &value), XR_SUCCESS);
    QVERIFY(value.isActive == XR_FALSE);
    get.subactionPath = XR_NULL_PATH;
    get.action = a.grip;
    XrActionStatePose pose{XR_TYPE_ACTION_STATE_POSE};
    XR_EXPECT(xrGetActionStatePose(session, &get, &pose), XR_SUCCESS);
    QVERIFY(pose.isActive == XR_TRUE);

    // The grip is located in STAGE, at the seated patient's right side (its left is +X).
    XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);
    const auto grip = locate(grip_right, stage, now);
    QVERIFY(grip.has_value());
    QVERIFY2(grip->position.x < -0.1f && grip->position.y > 0.4f && grip->position.y < 1.0f,
             qPrintable(QString("%1 %2").arg(grip->position.x).arg(grip->position.y)));

    // Haptics: recorded; bad vibrations refused.
    XrHapticActionInfo haptic_info{XR_TYPE_HAPTIC_ACTION_INFO};
    haptic_info.action = a.haptic;
    haptic_info.subactionPath = a.hands[1];
    XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
    vibration.amplitude = 0.75f;
    vibration.duration = 40'000'000;
    vibration.frequency = XR_FREQUENCY_UNSPECIFIED;
    XR_EXPECT(xrApplyHapticFeedback(session, &haptic_info,
                                    reinterpret_cast<const XrHapticBaseHeader*>(&vibration)),
              XR_SUCCESS);
    XR_EXPECT(xrStopHapticFeedback(session, &haptic_info), XR_SUCCESS);
    vibration.amplitude = 1.5f;
    XR_EXPECT(xrApplyHapticFeedback(session, &haptic_info,
                                    reinterpret_cast<const XrHapticBaseHeader*>(&vibration)),
              XR_ERROR_VALIDATION_FAILURE);
    haptic_info.action = a.select;
    vibration.amplitude = 0.5f;
    XR_EXPECT(xrApplyHapticFeedback(session, &haptic_info,
                                    reinterpret_cast<const XrHapticBaseHeader*>(&vibration)),
              XR_ERROR_ACTION_TYPE_MISMATCH);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
    QFile log(haptics);
    QVERIFY(log.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromLocal8Bit(log.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 2);
    QVERIFY2(lines[0].startsWith("apply ") && lines[0].contains(" haptic /user/hand/right ") &&
                 lines[0].contains("duration_ns=40000000") && lines[0].contains("amplitude=0.75"),
             qPrintable(lines[0]));
    QVERIFY2(lines[1].startsWith("stop ") && lines[1].endsWith("haptic /user/hand/right"),
             qPrintable(lines[1]));
  }

  void scripted_patient_reaches_and_answers_under_validation() {
    QTemporaryDir dir;
    const QString validation = dir.filePath("validation.txt");
    ScopedEnvironment env({{"EGOREACH_SIMXR_ANSWER", "threshold:1.5"},
                           {"XR_CORE_VALIDATION_FILE_NAME", validation.toStdString()}});
    XrInstance instance = create_instance({"XR_MND_headless", "XR_EGOREACH_simulated_patient"},
                                          nullptr, {kValidationLayer});
    QVERIFY(instance != XR_NULL_HANDLE);
    const auto set_scene = instance_function<PFN_xrSetSimulatedPatientSceneEGOREACH>(
        instance, "xrSetSimulatedPatientSceneEGOREACH");
    const auto get_answer = instance_function<PFN_xrGetSimulatedPatientAnswerEGOREACH>(
        instance, "xrGetSimulatedPatientAnswerEGOREACH");
    QVERIFY(set_scene != nullptr && get_answer != nullptr);
    XrSession session = create_headless_session(instance);
    const Actions a = make_actions(instance);
    XR_EXPECT(suggest_usual(instance, a), XR_SUCCESS);
    XR_EXPECT(attach(session, a), XR_SUCCESS);
    XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);
    XrSpace local = reference_space(session, XR_REFERENCE_SPACE_TYPE_LOCAL);
    XrSpace grip = action_space(session, a.grip, a.hands[1]);
    XrSpace aim = action_space(session, a.aim, a.hands[1]);
    QVERIFY(begin_and_focus(instance, session));

    // A target 30 cm in front of the resting right grip and 15 cm up, given in LOCAL
    // (the runtime brings it into STAGE).
    XrTime now = 0;
    XR_EXPECT(headless_frame(session, &now), XR_SUCCESS);
    const auto start = locate(grip, stage, now);
    const auto local_in_stage = locate(local, stage, now);
    QVERIFY(start && local_in_stage);
    const glm::vec3 forward = orientation(*local_in_stage) * glm::vec3(0.0f, 0.0f, -1.0f);
    const glm::vec3 target_stage = position(*start) + 0.30f * forward + glm::vec3(0, 0.15f, 0);
    const glm::vec3 target_local =
        glm::conjugate(orientation(*local_in_stage)) * (target_stage - position(*local_in_stage));
    XrSimulatedPatientSceneEGOREACH scene{XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH};
    scene.space = local;
    scene.reachingHand = a.hands[1];
    scene.targetActive = XR_TRUE;
    scene.targetSerial = 1;
    scene.targetPosition = {target_local.x, target_local.y, target_local.z};
    scene.targetRadius = 0.04f;
    float closest_m = 1e9f;
    for (int frame = 0; frame < 200; ++frame) {  // 2.2 s
      XR_EXPECT(headless_frame(session, &now), XR_SUCCESS);
      XR_EXPECT(sync(session, a.set), XR_SUCCESS);
      const auto g = locate(grip, stage, now);
      QVERIFY(g.has_value());
      closest_m = std::min(closest_m, glm::length(position(*g) - target_stage));
      scene.time = now;
      scene.displayedHandValid = XR_TRUE;
      const glm::vec3 shown =
          glm::conjugate(orientation(*local_in_stage)) * (position(*g) - position(*local_in_stage));
      scene.displayedHandPosition = {shown.x, shown.y, shown.z};
      XR_EXPECT(set_scene(session, &scene), XR_SUCCESS);
    }
    // The grip sits a few centimetres from the palm centre the patient brings to the target.
    QVERIFY2(closest_m < 0.06f, qPrintable(QString::number(closest_m)));
    QVERIFY(glm::length(position(*start) - target_stage) > 0.3f);

    // The question, at +3 dB: above the threshold policy's 1.5 dB, so "no" (noticed), given
    // by pointing at the no button and pressing select, and readable by the extension.
    XrSimulatedPatientAnswerStateEGOREACH answer{XR_TYPE_SIMULATED_PATIENT_ANSWER_STATE_EGOREACH};
    XR_EXPECT(get_answer(session, &answer), XR_SUCCESS);
    QCOMPARE(answer.answer, XR_SIMULATED_PATIENT_ANSWER_NONE_EGOREACH);
    const glm::vec3 yes = position(*start) + 0.5f * forward + glm::vec3(-0.1f, 0.3f, 0.0f);
    const glm::vec3 no = position(*start) + 0.5f * forward + glm::vec3(0.1f, 0.3f, 0.0f);
    scene.space = stage;
    scene.targetActive = XR_FALSE;
    scene.displayedHandValid = XR_FALSE;
    scene.questionActive = XR_TRUE;
    scene.questionSerial = 1;
    scene.questionGainDb = 3.0f;
    scene.answerButtonsValid = XR_TRUE;
    scene.yesButtonPosition = {yes.x, yes.y, yes.z};
    scene.noButtonPosition = {no.x, no.y, no.z};
    bool pressed = false;
    float aim_error_when_pressed = 1e9f;
    for (int frame = 0; frame < 120 && !pressed; ++frame) {
      XR_EXPECT(headless_frame(session, &now), XR_SUCCESS);
      scene.time = now;
      XR_EXPECT(set_scene(session, &scene), XR_SUCCESS);
      XR_EXPECT(sync(session, a.set), XR_SUCCESS);
      XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
      get.action = a.select;
      get.subactionPath = a.hands[1];
      XrActionStateBoolean select{XR_TYPE_ACTION_STATE_BOOLEAN};
      XR_EXPECT(xrGetActionStateBoolean(session, &get, &select), XR_SUCCESS);
      if (select.currentState == XR_TRUE && select.changedSinceLastSync == XR_TRUE) {
        pressed = true;
        const auto ray = locate(aim, stage, now);
        QVERIFY(ray.has_value());
        const glm::vec3 direction = orientation(*ray) * glm::vec3(0.0f, 0.0f, -1.0f);
        const glm::vec3 to_no = glm::normalize(no - position(*ray));
        aim_error_when_pressed = std::acos(std::min(1.0f, glm::dot(direction, to_no)));
      }
    }
    QVERIFY(pressed);
    QVERIFY2(aim_error_when_pressed < 0.01f, qPrintable(QString::number(aim_error_when_pressed)));
    XR_EXPECT(get_answer(session, &answer), XR_SUCCESS);
    QCOMPARE(answer.questionSerial, 1u);
    QCOMPARE(answer.answer, XR_SIMULATED_PATIENT_ANSWER_NO_EGOREACH);
    // A second question at 1 dB: "yes".
    scene.questionSerial = 2;
    scene.questionGainDb = -1.0f;
    for (int frame = 0; frame < 80; ++frame) {
      XR_EXPECT(headless_frame(session, &now), XR_SUCCESS);
      scene.time = now;
      XR_EXPECT(set_scene(session, &scene), XR_SUCCESS);
    }
    XR_EXPECT(get_answer(session, &answer), XR_SUCCESS);
    QCOMPARE(answer.questionSerial, 2u);
    QCOMPARE(answer.answer, XR_SIMULATED_PATIENT_ANSWER_YES_EGOREACH);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
    QVERIFY2(validation_messages(validation).isEmpty(),
             qPrintable(validation_messages(validation)));
  }

  // What makes an absent report a clean run: misuse under the layer lands in its file.
  void the_validation_layer_reports_to_its_file() {
    QTemporaryDir dir;
    const QString validation = dir.filePath("validation.txt");
    ScopedEnvironment env({{"XR_CORE_VALIDATION_FILE_NAME", validation.toStdString()}});
    XrInstance instance = create_instance({"XR_MND_headless"}, nullptr, {kValidationLayer});
    QVERIFY(instance != XR_NULL_HANDLE);
    XrSystemGetInfo wrong{XR_TYPE_SESSION_CREATE_INFO};
    wrong.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    XR_EXPECT(xrGetSystem(instance, &wrong, &system), XR_ERROR_VALIDATION_FAILURE);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
    QVERIFY2(validation_messages(validation).contains("VUID-XrSystemGetInfo-type-type"),
             qPrintable(validation_messages(validation)));
  }

  void the_extension_refuses_misuse() {
    XrInstance instance = create_instance({"XR_MND_headless", "XR_EGOREACH_simulated_patient"});
    const auto set_scene = instance_function<PFN_xrSetSimulatedPatientSceneEGOREACH>(
        instance, "xrSetSimulatedPatientSceneEGOREACH");
    XrSession session = create_headless_session(instance);
    XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);
    XrSimulatedPatientSceneEGOREACH scene{XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH};
    scene.space = stage;
    scene.time = 0;
    XR_EXPECT(set_scene(session, &scene), XR_ERROR_TIME_INVALID);
    scene.time = 1;
    scene.targetPosition.x = NAN;
    XR_EXPECT(set_scene(session, &scene), XR_ERROR_VALIDATION_FAILURE);
    scene.targetPosition.x = 0.0f;
    scene.reachingHand = path(instance, "/user/head");
    XR_EXPECT(set_scene(session, &scene), XR_ERROR_PATH_UNSUPPORTED);
    scene.reachingHand = XR_NULL_PATH;
    scene.space = reinterpret_cast<XrSpace>(0x42);
    XR_EXPECT(set_scene(session, &scene), XR_ERROR_HANDLE_INVALID);
    scene.space = stage;
    scene.type = XR_TYPE_FRAME_STATE;
    XR_EXPECT(set_scene(session, &scene), XR_ERROR_VALIDATION_FAILURE);
    scene.type = XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH;
    XR_EXPECT(set_scene(reinterpret_cast<XrSession>(0x42), &scene), XR_ERROR_HANDLE_INVALID);
    XR_EXPECT(set_scene(session, &scene), XR_SUCCESS);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
  }

  void opengl_session_swapchains_frames_and_dumps() {
    std::string why;
    auto gl = GlTestContext::create(why);
    if (gl == nullptr)
      QSKIP(why.c_str());
    QTemporaryDir dir;
    ScopedEnvironment env({{"EGOREACH_SIMXR_DUMP", dir.path().toStdString()},
                           {"EGOREACH_SIMXR_DUMP_EVERY", "2"},
                           {"EGOREACH_SIMXR_EYE_SIZE", "64x48"}});
    XrInstance instance =
        create_instance({"XR_KHR_opengl_enable", "XR_KHR_composition_layer_depth"});
    QVERIFY(instance != XR_NULL_HANDLE);
    const XrGraphicsBindingOpenGLXlibKHR binding = gl->binding();
    XrSessionCreateInfo create{XR_TYPE_SESSION_CREATE_INFO};
    create.next = &binding;
    create.systemId = hmd_system(instance);
    XrSession session = XR_NULL_HANDLE;
    XR_EXPECT(xrCreateSession(instance, &create, &session),
              XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING);
    const auto requirements = instance_function<PFN_xrGetOpenGLGraphicsRequirementsKHR>(
        instance, "xrGetOpenGLGraphicsRequirementsKHR");
    XrGraphicsRequirementsOpenGLKHR req{XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR};
    XR_EXPECT(requirements(instance, create.systemId, &req), XR_SUCCESS);
    QVERIFY(req.minApiVersionSupported <= XR_MAKE_VERSION(3, 3, 0));
    XR_EXPECT(xrCreateSession(instance, &create, &session), XR_SUCCESS);

    uint32_t count = 0;
    XR_EXPECT(xrEnumerateSwapchainFormats(session, 0, &count, nullptr), XR_SUCCESS);
    std::vector<int64_t> formats(count);
    XR_EXPECT(xrEnumerateSwapchainFormats(session, count, &count, formats.data()), XR_SUCCESS);
    for (const int64_t wanted :
         {0x8058 /*RGBA8*/, 0x8059 /*RGB10_A2*/, 0x881A /*RGBA16F*/, 0x8F97 /*RGBA8_SNORM*/})
      QVERIFY(std::find(formats.begin(), formats.end(), wanted) != formats.end());
    XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT;
    info.format = 0x8C43;  // GL_SRGB8_ALPHA8: not offered
    info.width = 64;
    info.height = 48;
    info.sampleCount = info.faceCount = info.arraySize = info.mipCount = 1;
    XrSwapchain swapchain[2] = {XR_NULL_HANDLE, XR_NULL_HANDLE};
    XR_EXPECT(xrCreateSwapchain(session, &info, &swapchain[0]),
              XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
    info.format = 0x8058;
    info.sampleCount = 4;
    XR_EXPECT(xrCreateSwapchain(session, &info, &swapchain[0]), XR_ERROR_FEATURE_UNSUPPORTED);
    info.sampleCount = 1;
    info.width = 0;
    XR_EXPECT(xrCreateSwapchain(session, &info, &swapchain[0]), XR_ERROR_VALIDATION_FAILURE);
    info.width = 64;
    std::vector<XrSwapchainImageOpenGLKHR> images[2];
    for (int eye = 0; eye < 2; ++eye) {
      XR_EXPECT(xrCreateSwapchain(session, &info, &swapchain[eye]), XR_SUCCESS);
      XR_EXPECT(xrEnumerateSwapchainImages(swapchain[eye], 0, &count, nullptr), XR_SUCCESS);
      QCOMPARE(count, 3u);
      images[eye].assign(count, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
      XR_EXPECT(xrEnumerateSwapchainImages(
                    swapchain[eye], count, &count,
                    reinterpret_cast<XrSwapchainImageBaseHeader*>(images[eye].data())),
                XR_SUCCESS);
      for (const auto& image : images[eye]) {
        int w = 0, h = 0;
        QVERIFY2(gl->texture_size(image.image, w, h), "a real GL texture");
        QCOMPARE(w, 64);
        QCOMPARE(h, 48);
      }
    }
    // Acquire, wait, release in order.
    XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
    wait.timeout = XR_INFINITE_DURATION;
    uint32_t index = 0;
    XR_EXPECT(xrWaitSwapchainImage(swapchain[0], &wait), XR_ERROR_CALL_ORDER_INVALID);
    XR_EXPECT(xrReleaseSwapchainImage(swapchain[0], nullptr), XR_ERROR_CALL_ORDER_INVALID);
    for (uint32_t i = 0; i < 3; ++i) {
      XR_EXPECT(xrAcquireSwapchainImage(swapchain[0], nullptr, &index), XR_SUCCESS);
      QCOMPARE(index, i);
    }
    XR_EXPECT(xrAcquireSwapchainImage(swapchain[0], nullptr, &index), XR_ERROR_CALL_ORDER_INVALID);
    XR_EXPECT(xrReleaseSwapchainImage(swapchain[0], nullptr), XR_ERROR_CALL_ORDER_INVALID);
    for (int i = 0; i < 3; ++i) {
      XR_EXPECT(xrWaitSwapchainImage(swapchain[0], &wait), XR_SUCCESS);
      XR_EXPECT(xrWaitSwapchainImage(swapchain[0], &wait), XR_ERROR_CALL_ORDER_INVALID);
      XR_EXPECT(xrReleaseSwapchainImage(swapchain[0], nullptr), XR_SUCCESS);
    }

    XrSpace local = reference_space(session, XR_REFERENCE_SPACE_TYPE_LOCAL);
    QVERIFY(wait_for_state(instance, session, XR_SESSION_STATE_READY, false));
    XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
    begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO;
    XR_EXPECT(xrBeginSession(session, &begin), XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED);
    begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
    XR_EXPECT(xrBeginSession(session, &begin), XR_SUCCESS);

    // Four frames: each eye cleared to its colour with a square of another at a known place.
    const float red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1}, blue[4] = {0, 0, 1, 1},
                white[4] = {1, 1, 1, 1};
    bool rendered = false;
    for (int frame = 1; frame <= 4; ++frame) {
      XrFrameState state{XR_TYPE_FRAME_STATE};
      XR_EXPECT(xrWaitFrame(session, nullptr, &state), XR_SUCCESS);
      XR_EXPECT(xrBeginFrame(session, nullptr), XR_SUCCESS);
      poll_states(instance);
      XrView eyes[2] = {{XR_TYPE_VIEW}, {XR_TYPE_VIEW}};
      XrViewLocateInfo locate_info{XR_TYPE_VIEW_LOCATE_INFO};
      locate_info.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
      locate_info.displayTime = state.predictedDisplayTime;
      locate_info.space = local;
      XrViewState view_state{XR_TYPE_VIEW_STATE};
      XR_EXPECT(xrLocateViews(session, &locate_info, &view_state, 2, &count, eyes), XR_SUCCESS);
      XrCompositionLayerProjectionView views[2] = {{XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW},
                                                   {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}};
      for (int eye = 0; eye < 2; ++eye) {
        XR_EXPECT(xrAcquireSwapchainImage(swapchain[eye], nullptr, &index), XR_SUCCESS);
        XR_EXPECT(xrWaitSwapchainImage(swapchain[eye], &wait), XR_SUCCESS);
        // The square sits 8..23 x 4..11 from the bottom left (GL), 16 x 8 pixels.
        QVERIFY(gl->paint(images[eye][index].image, eye == 0 ? red : blue, 8, 4, 16, 8,
                          eye == 0 ? green : white));
        XR_EXPECT(xrReleaseSwapchainImage(swapchain[eye], nullptr), XR_SUCCESS);
        views[eye].pose = eyes[eye].pose;
        views[eye].fov = eyes[eye].fov;
        views[eye].subImage.swapchain = swapchain[eye];
        views[eye].subImage.imageRect = {{0, 0}, {64, 48}};
      }
      XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
      layer.space = local;
      layer.viewCount = 2;
      layer.views = views;
      const XrCompositionLayerBaseHeader* layers[] = {
          reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer)};
      XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
      end.displayTime = state.predictedDisplayTime;
      end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
      end.layerCount = 1;
      end.layers = layers;
      if (frame == 1) {
        views[1].subImage.imageRect = {{10, 0}, {64, 48}};
        XR_EXPECT(xrEndFrame(session, &end), XR_ERROR_SWAPCHAIN_RECT_INVALID);
        views[1].subImage.imageRect = {{0, 0}, {64, 48}};
        layer.viewCount = 1;
        XR_EXPECT(xrEndFrame(session, &end), XR_ERROR_VALIDATION_FAILURE);
        layer.viewCount = 2;
        views[0].pose.orientation = {0.0f, 0.0f, 0.0f, 0.0f};
        XR_EXPECT(xrEndFrame(session, &end), XR_ERROR_POSE_INVALID);
        views[0].pose = eyes[0].pose;
        layer.space = reinterpret_cast<XrSpace>(0x77);
        XR_EXPECT(xrEndFrame(session, &end), XR_ERROR_HANDLE_INVALID);
        layer.space = local;
      }
      rendered = rendered || state.shouldRender == XR_TRUE;
      XR_EXPECT(xrEndFrame(session, &end), XR_SUCCESS);
    }
    QVERIFY(rendered);
    XR_EXPECT(xrDestroySwapchain(swapchain[0]), XR_SUCCESS);
    XR_EXPECT(xrDestroySwapchain(swapchain[0]), XR_ERROR_HANDLE_INVALID);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);  // writes what is queued

    // Frames 2 and 4 dumped, each eye as submitted: PNG rows run top to bottom, so the
    // square's GL rows 4..11 are image rows 36..43.
    for (const int frame : {2, 4}) {
      for (int eye = 0; eye < 2; ++eye) {
        const QString name =
            dir.filePath(QString("frame-%1-view-%2.png").arg(frame, 6, 10, QChar('0')).arg(eye));
        QImage image(name);
        QVERIFY2(!image.isNull(), qPrintable(name));
        QCOMPARE(image.size(), QSize(64, 48));
        const QColor outside = eye == 0 ? QColor(255, 0, 0) : QColor(0, 0, 255);
        const QColor inside = eye == 0 ? QColor(0, 255, 0) : QColor(255, 255, 255);
        for (int y = 0; y < 48; ++y)
          for (int x = 0; x < 64; ++x) {
            const bool in_square = x >= 8 && x < 24 && y >= 36 && y < 44;
            const QColor seen = image.pixelColor(x, y);
            QVERIFY2(seen.rgb() == (in_square ? inside : outside).rgb(),
                     qPrintable(QString("%1 eye %2 at %3,%4").arg(name).arg(eye).arg(x).arg(y)));
          }
      }
      QFile record(dir.filePath(QString("frame-%1.json").arg(frame, 6, 10, QChar('0'))));
      QVERIFY(record.open(QIODevice::ReadOnly));
      const QJsonObject json = QJsonDocument::fromJson(record.readAll()).object();
      QCOMPARE(json["frame"].toInt(), frame);
      const QJsonArray views = json["views"].toArray();
      QCOMPARE(views.size(), 2);
      // The eyes 63 mm apart in STAGE.
      const QJsonArray left = views[0].toObject()["pose_in_stage"].toObject()["position"].toArray();
      const QJsonArray right =
          views[1].toObject()["pose_in_stage"].toObject()["position"].toArray();
      const double dx = left[0].toDouble() - right[0].toDouble();
      const double dz = left[2].toDouble() - right[2].toDouble();
      QVERIFY(std::fabs(std::sqrt(dx * dx + dz * dz) - 0.063) < 1e-4);
    }
    for (const int frame : {1, 3})
      QVERIFY(!QFile::exists(
          dir.filePath(QString("frame-%1-view-0.png").arg(frame, 6, 10, QChar('0')))));
  }

  void replays_a_recording_through_located_spaces() {
    if (!QFile::exists(QString::fromStdString(kMocap)))
      QSKIP("../shared/mocap is absent");
    auto motion = read_bvh_file(kMocap);
    QVERIFY(motion.ok());
    const BvhMotion& m = motion.value();
    // The runtime reads the mounts in the first frame.
    auto model = tracking::make_headset_model(m.skeleton, m.pose_at(0));
    QVERIFY2(model.ok(), model.ok() ? "" : model.error().c_str());
    std::vector<tracking::TrackedDevices> expected(static_cast<std::size_t>(m.frame_count));
    std::vector<RigidTransform> global(static_cast<std::size_t>(m.skeleton.joint_count()));
    Pose pose = m.pose_at(0);
    for (int f = 0; f < m.frame_count; ++f) {
      m.pose_at(f, pose);
      compute_global_transforms(m.skeleton, pose, global);
      expected[static_cast<std::size_t>(f)] =
          tracking::derive_tracked_devices(m.skeleton, global, model.value());
    }

    QTemporaryDir dir;
    const QString validation = dir.filePath("validation.txt");
    ScopedEnvironment env({{"EGOREACH_SIMXR_MOTION", kMocap},
                           {"XR_CORE_VALIDATION_FILE_NAME", validation.toStdString()}});
    XrInstance instance = create_instance({"XR_MND_headless"}, nullptr, {kValidationLayer});
    QVERIFY(instance != XR_NULL_HANDLE);
    XrSession session = create_headless_session(instance);
    const Actions a = make_actions(instance);
    XR_EXPECT(suggest_usual(instance, a), XR_SUCCESS);
    XR_EXPECT(attach(session, a), XR_SUCCESS);
    XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);
    XrSpace view = reference_space(session, XR_REFERENCE_SPACE_TYPE_VIEW);
    XrSpace grips[2] = {action_space(session, a.grip, a.hands[0]),
                        action_space(session, a.grip, a.hands[1])};
    XrSpace aims[2] = {action_space(session, a.aim, a.hands[0]),
                       action_space(session, a.aim, a.hands[1])};
    QVERIFY(begin_and_focus(instance, session));

    // Which frame a located head, grips and aims are: exactly one, all within 10 um and
    // 1e-4 rad of the derived poses.
    const auto matching_frame = [&](XrTime time) -> int {
      const auto head = locate(view, stage, time);
      if (!head)
        return -1;
      int found = -1;
      for (int f = 0; f < m.frame_count; ++f) {
        const tracking::TrackedDevices& d = expected[static_cast<std::size_t>(f)];
        const auto close = [](const XrPosef& p, const tracking::DevicePose& e) {
          return glm::length(position(p) - e.position_m) < 1e-5f &&
                 angle_between(orientation(p), e.orientation) < 1e-3f;
        };
        if (!close(*head, d.head))
          continue;
        bool all = true;
        for (int hand = 0; hand < 2; ++hand) {
          const auto g = locate(grips[hand], stage, time);
          const auto r = locate(aims[hand], stage, time);
          all = all && g && r && close(*g, d.grip[static_cast<std::size_t>(hand)]) &&
                close(*r, d.aim[static_cast<std::size_t>(hand)]);
        }
        if (all) {
          if (found >= 0)
            return -2;  // ambiguous
          found = f;
        }
      }
      return found;
    };
    XrTime now = 0;
    XR_EXPECT(headless_frame(session, &now), XR_SUCCESS);
    const int first = matching_frame(now);
    QVERIFY2(first >= 0, qPrintable(QString::number(first)));
    // 0.5 s later: 60 frames of the 120 Hz recording later (within one frame of rounding),
    // modulo its length.
    const int later = matching_frame(now + 500'000'000);
    const int step = (later - first + m.frame_count) % m.frame_count;
    QVERIFY2(std::abs(step - 60) <= 1, qPrintable(QString("%1 -> %2").arg(first).arg(later)));
    // After the end, it loops.
    const double length_s = m.frame_time_s * m.frame_count;
    const int looped = matching_frame(now + static_cast<XrTime>(length_s * 1e9));
    QVERIFY2(std::abs(looped - first) <= 1, qPrintable(QString("%1 vs %2").arg(looped).arg(first)));
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
    QVERIFY2(validation_messages(validation).isEmpty(),
             qPrintable(validation_messages(validation)));
  }

  // The recording's devices, every optional one worn, frame by frame (the runtime reads the
  // mounts in the first frame); empty when it cannot be read.
  static std::vector<tracking::TrackedDevices> recorded_devices() {
    const auto motion = read_bvh_file(kMocap);
    if (!motion)
      return {};
    const BvhMotion& m = motion.value();
    tracking::HeadsetOptions options;
    options.trackers.fill(true);
    options.hand_tracking = true;
    const auto model = tracking::make_headset_model(m.skeleton, m.pose_at(0), options);
    std::vector<tracking::TrackedDevices> devices;
    if (!model)
      return devices;
    std::vector<RigidTransform> global(static_cast<std::size_t>(m.skeleton.joint_count()));
    Pose pose = m.pose_at(0);
    for (int f = 0; f < m.frame_count; ++f) {
      m.pose_at(f, pose);
      compute_global_transforms(m.skeleton, pose, global);
      devices.push_back(tracking::derive_tracked_devices(m.skeleton, global, model.value()));
    }
    return devices;
  }

  void device_extensions_need_their_settings_and_enabling() {
    // Not offered without their settings: listed nowhere, refused at creation.
    std::uint32_t count = 0;
    XR_EXPECT(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr), XR_SUCCESS);
    std::vector<XrExtensionProperties> listed(count, {XR_TYPE_EXTENSION_PROPERTIES});
    XR_EXPECT(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, listed.data()),
              XR_SUCCESS);
    for (const XrExtensionProperties& e : listed)
      QVERIFY2(std::strcmp(e.extensionName, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME) != 0 &&
                   std::strcmp(e.extensionName, XR_EXT_HAND_TRACKING_EXTENSION_NAME) != 0,
               e.extensionName);
    XrResult result = XR_SUCCESS;
    QVERIFY(create_instance({"XR_MND_headless", XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME},
                            &result) == XR_NULL_HANDLE);
    QCOMPARE(result, XR_ERROR_EXTENSION_NOT_PRESENT);
    QVERIFY(create_instance({"XR_MND_headless", XR_EXT_HAND_TRACKING_EXTENSION_NAME}, &result) ==
            XR_NULL_HANDLE);
    QCOMPARE(result, XR_ERROR_EXTENSION_NOT_PRESENT);

    // Offered, with their revisions, but not enabled: their functions, profile and paths are
    // unsupported, and the system property is left alone.
    ScopedEnvironment env(
        {{"EGOREACH_SIMXR_TRACKERS", "left_elbow"}, {"EGOREACH_SIMXR_HAND_TRACKING", "1"}});
    XR_EXPECT(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr), XR_SUCCESS);
    listed.assign(count, {XR_TYPE_EXTENSION_PROPERTIES});
    XR_EXPECT(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, listed.data()),
              XR_SUCCESS);
    std::map<std::string, std::uint32_t> versions;
    for (const XrExtensionProperties& e : listed)
      versions[e.extensionName] = e.extensionVersion;
    QCOMPARE(versions[XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME], 1u);
    QCOMPARE(versions[XR_EXT_HAND_TRACKING_EXTENSION_NAME], 4u);
    XrInstance instance = create_instance({"XR_MND_headless"});
    QVERIFY(instance != XR_NULL_HANDLE);
    for (const char* name : {"xrEnumerateViveTrackerPathsHTCX", "xrCreateHandTrackerEXT",
                             "xrLocateHandJointsEXT", "xrDestroyHandTrackerEXT"}) {
      PFN_xrVoidFunction function = nullptr;
      XR_EXPECT(xrGetInstanceProcAddr(instance, name, &function), XR_ERROR_FUNCTION_UNSUPPORTED);
    }
    const Actions a = make_actions(instance);
    XR_EXPECT(suggest(instance, "/interaction_profiles/htc/vive_tracker_htcx",
                      {{a.grip, "/user/vive_tracker_htcx/role/left_elbow/input/grip/pose"}}),
              XR_ERROR_PATH_UNSUPPORTED);
    const XrPath role = path(instance, "/user/vive_tracker_htcx/role/left_elbow");
    QVERIFY(make_action(a.set, "tracker", XR_ACTION_TYPE_POSE_INPUT,
                        std::array{role, role}.data()) == XR_NULL_HANDLE);
    XrSystemProperties properties{XR_TYPE_SYSTEM_PROPERTIES};
    XrSystemHandTrackingPropertiesEXT hand{XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT};
    properties.next = &hand;
    XR_EXPECT(xrGetSystemProperties(instance, hmd_system(instance), &properties), XR_SUCCESS);
    QCOMPARE(hand.supportsHandTracking, XrBool32{XR_FALSE});
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);

    // Enabled: the paths' array must hold XrViveTrackerPathsHTCX.
    instance =
        create_instance({"XR_MND_headless", XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME});
    QVERIFY(instance != XR_NULL_HANDLE);
    const auto enumerate = instance_function<PFN_xrEnumerateViveTrackerPathsHTCX>(
        instance, "xrEnumerateViveTrackerPathsHTCX");
    QVERIFY(enumerate != nullptr);
    XrViveTrackerPathsHTCX wrong{XR_TYPE_SPACE_LOCATION};
    XR_EXPECT(enumerate(instance, 1, &count, &wrong), XR_ERROR_VALIDATION_FAILURE);
    XR_EXPECT(enumerate(instance, 1, nullptr, &wrong), XR_ERROR_VALIDATION_FAILURE);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
  }

  void vive_trackers_connect_bind_and_follow_the_replay() {
    if (!QFile::exists(QString::fromStdString(kMocap)))
      QSKIP("../shared/mocap is absent");
    const std::vector<tracking::TrackedDevices> expected = recorded_devices();
    QVERIFY(!expected.empty());
    QTemporaryDir dir;
    const QString validation = dir.filePath("validation.txt");
    ScopedEnvironment env({{"EGOREACH_SIMXR_MOTION", kMocap},
                           {"EGOREACH_SIMXR_TRACKERS", "chest,left_elbow"},
                           {"XR_CORE_VALIDATION_FILE_NAME", validation.toStdString()}});
    XrInstance instance =
        create_instance({"XR_MND_headless", XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME},
                        nullptr, {kValidationLayer});
    QVERIFY(instance != XR_NULL_HANDLE);
    // One connection event per worn tracker, in role order, with its paths.
    std::vector<std::string> connected;
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (xrPollEvent(instance, &event) == XR_SUCCESS) {
      if (event.type == XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX) {
        const auto& c = *reinterpret_cast<const XrEventDataViveTrackerConnectedHTCX*>(&event);
        QVERIFY(c.paths != nullptr && c.paths->type == XR_TYPE_VIVE_TRACKER_PATHS_HTCX);
        char text[XR_MAX_PATH_LENGTH];
        std::uint32_t n = 0;
        XR_EXPECT(xrPathToString(instance, c.paths->rolePath, sizeof text, &n, text), XR_SUCCESS);
        connected.emplace_back(text);
        XR_EXPECT(xrPathToString(instance, c.paths->persistentPath, sizeof text, &n, text),
                  XR_SUCCESS);
        QVERIFY2(std::string(text).starts_with("/devices/htc/vive_tracker_htcx/"), text);
      }
      event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
    QVERIFY((connected == std::vector<std::string>{"/user/vive_tracker_htcx/role/left_elbow",
                                                   "/user/vive_tracker_htcx/role/chest"}));
    // The same paths, by the two-call idiom.
    const auto enumerate = instance_function<PFN_xrEnumerateViveTrackerPathsHTCX>(
        instance, "xrEnumerateViveTrackerPathsHTCX");
    QVERIFY(enumerate != nullptr);
    std::uint32_t count = 0;
    XR_EXPECT(enumerate(instance, 0, &count, nullptr), XR_SUCCESS);
    QCOMPARE(count, 2u);
    std::array<XrViveTrackerPathsHTCX, 2> paths{};
    paths.fill({XR_TYPE_VIVE_TRACKER_PATHS_HTCX});
    XR_EXPECT(enumerate(instance, 1, &count, paths.data()), XR_ERROR_SIZE_INSUFFICIENT);
    XR_EXPECT(enumerate(instance, 2, &count, paths.data()), XR_SUCCESS);
    QCOMPARE(paths[0].rolePath, path(instance, "/user/vive_tracker_htcx/role/left_elbow"));
    QCOMPARE(paths[1].rolePath, path(instance, "/user/vive_tracker_htcx/role/chest"));

    XrSession session = create_headless_session(instance);
    const Actions a = make_actions(instance);
    XR_EXPECT(suggest_usual(instance, a), XR_SUCCESS);
    const std::array<XrPath, 3> roles = {path(instance, "/user/vive_tracker_htcx/role/left_elbow"),
                                         path(instance, "/user/vive_tracker_htcx/role/chest"),
                                         path(instance, "/user/vive_tracker_htcx/role/waist")};
    XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
    std::strcpy(info.actionName, "body");
    std::strcpy(info.localizedActionName, "Body");
    info.actionType = XR_ACTION_TYPE_POSE_INPUT;
    info.countSubactionPaths = 3;
    info.subactionPaths = roles.data();
    XrAction body = XR_NULL_HANDLE;
    XR_EXPECT(xrCreateAction(a.set, &info, &body), XR_SUCCESS);
    XR_EXPECT(suggest(instance, "/interaction_profiles/htc/vive_tracker_htcx",
                      {{body, "/user/vive_tracker_htcx/role/left_elbow/input/aim/pose"}}),
              XR_ERROR_PATH_UNSUPPORTED);
    XR_EXPECT(suggest(instance, "/interaction_profiles/htc/vive_tracker_htcx",
                      {{body, "/user/vive_tracker_htcx/role/nose/input/grip/pose"}}),
              XR_ERROR_PATH_UNSUPPORTED);
    XR_EXPECT(suggest(instance, "/interaction_profiles/htc/vive_tracker_htcx",
                      {{body, "/user/vive_tracker_htcx/role/left_elbow/input/grip/pose"},
                       {body, "/user/vive_tracker_htcx/role/chest/input/grip/pose"},
                       {body, "/user/vive_tracker_htcx/role/waist/input/grip/pose"}}),
              XR_SUCCESS);
    XR_EXPECT(attach(session, a), XR_SUCCESS);
    XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);
    std::array<XrSpace, 3> spaces{};
    for (std::size_t i = 0; i < 3; ++i)
      spaces[i] = action_space(session, body, roles[i]);
    QVERIFY(begin_and_focus(instance, session));
    XR_EXPECT(sync(session, a.set), XR_SUCCESS);
    // The worn trackers' profile is the tracker's; the hands keep a controller's; the waist
    // tracker, not worn, has none and is inactive.
    XrInteractionProfileState profile{XR_TYPE_INTERACTION_PROFILE_STATE};
    XR_EXPECT(xrGetCurrentInteractionProfile(session, roles[0], &profile), XR_SUCCESS);
    QCOMPARE(profile.interactionProfile,
             path(instance, "/interaction_profiles/htc/vive_tracker_htcx"));
    XR_EXPECT(xrGetCurrentInteractionProfile(session, roles[2], &profile), XR_SUCCESS);
    QCOMPARE(profile.interactionProfile, XrPath{XR_NULL_PATH});
    XR_EXPECT(xrGetCurrentInteractionProfile(session, a.hands[1], &profile), XR_SUCCESS);
    QCOMPARE(profile.interactionProfile,
             path(instance, "/interaction_profiles/oculus/touch_controller"));
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.action = body;
    XrActionStatePose pose{XR_TYPE_ACTION_STATE_POSE};
    for (std::size_t i = 0; i < 3; ++i) {
      get.subactionPath = roles[i];
      XR_EXPECT(xrGetActionStatePose(session, &get, &pose), XR_SUCCESS);
      QCOMPARE(pose.isActive, i < 2 ? XrBool32{XR_TRUE} : XrBool32{XR_FALSE});
    }
    // The worn trackers are where the recording's frame puts them (one frame for both).
    XrTime now = 0;
    XR_EXPECT(headless_frame(session, &now), XR_SUCCESS);
    const auto elbow = locate(spaces[0], stage, now);
    const auto chest = locate(spaces[1], stage, now);
    QVERIFY(elbow && chest && !locate(spaces[2], stage, now));
    int frames = 0;
    for (const tracking::TrackedDevices& d : expected) {
      const auto close = [](const XrPosef& p, const tracking::DevicePose& e) {
        return glm::length(position(p) - e.position_m) < 1e-5f &&
               angle_between(orientation(p), e.orientation) < 1e-3f;
      };
      frames += close(*elbow, d.tracker(tracking::TrackerRole::kLeftElbow)) &&
                        close(*chest, d.tracker(tracking::TrackerRole::kChest))
                    ? 1
                    : 0;
    }
    QCOMPARE(frames, 1);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
    QVERIFY2(validation_messages(validation).isEmpty(),
             qPrintable(validation_messages(validation)));
  }

  void hand_tracking_locates_the_joints_and_refuses_misuse() {
    if (!QFile::exists(QString::fromStdString(kMocap)))
      QSKIP("../shared/mocap is absent");
    const std::vector<tracking::TrackedDevices> expected = recorded_devices();
    QVERIFY(!expected.empty());
    ScopedEnvironment env(
        {{"EGOREACH_SIMXR_MOTION", kMocap}, {"EGOREACH_SIMXR_HAND_TRACKING", "1"}});
    XrInstance instance = create_instance({"XR_MND_headless", XR_EXT_HAND_TRACKING_EXTENSION_NAME});
    QVERIFY(instance != XR_NULL_HANDLE);
    XrSystemProperties properties{XR_TYPE_SYSTEM_PROPERTIES};
    XrSystemHandTrackingPropertiesEXT supported{XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT};
    properties.next = &supported;
    XR_EXPECT(xrGetSystemProperties(instance, hmd_system(instance), &properties), XR_SUCCESS);
    QCOMPARE(supported.supportsHandTracking, XrBool32{XR_TRUE});
    const auto create =
        instance_function<PFN_xrCreateHandTrackerEXT>(instance, "xrCreateHandTrackerEXT");
    const auto destroy =
        instance_function<PFN_xrDestroyHandTrackerEXT>(instance, "xrDestroyHandTrackerEXT");
    const auto locate_joints =
        instance_function<PFN_xrLocateHandJointsEXT>(instance, "xrLocateHandJointsEXT");
    QVERIFY(create != nullptr && destroy != nullptr && locate_joints != nullptr);
    XrSession session = create_headless_session(instance);
    XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);

    XrHandTrackerCreateInfoEXT info{XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT};
    info.hand = XR_HAND_RIGHT_EXT;
    info.handJointSet = XR_HAND_JOINT_SET_DEFAULT_EXT;
    XrHandTrackerEXT right = XR_NULL_HANDLE, left = XR_NULL_HANDLE, bad = XR_NULL_HANDLE;
    info.type = XR_TYPE_SPACE_LOCATION;
    XR_EXPECT(create(session, &info, &bad), XR_ERROR_VALIDATION_FAILURE);
    info.type = XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT;
    info.hand = static_cast<XrHandEXT>(3);
    XR_EXPECT(create(session, &info, &bad), XR_ERROR_VALIDATION_FAILURE);
    info.hand = XR_HAND_RIGHT_EXT;
    info.handJointSet = static_cast<XrHandJointSetEXT>(1);
    XR_EXPECT(create(session, &info, &bad), XR_ERROR_VALIDATION_FAILURE);
    info.handJointSet = XR_HAND_JOINT_SET_DEFAULT_EXT;
    XR_EXPECT(create(XR_NULL_HANDLE, &info, &bad), XR_ERROR_HANDLE_INVALID);
    XR_EXPECT(create(session, &info, &right), XR_SUCCESS);
    info.hand = XR_HAND_LEFT_EXT;
    XR_EXPECT(create(session, &info, &left), XR_SUCCESS);

    std::array<XrHandJointLocationEXT, XR_HAND_JOINT_COUNT_EXT> joints{};
    std::array<XrHandJointVelocityEXT, XR_HAND_JOINT_COUNT_EXT> speeds{};
    XrHandJointVelocitiesEXT velocities{XR_TYPE_HAND_JOINT_VELOCITIES_EXT};
    velocities.jointCount = XR_HAND_JOINT_COUNT_EXT;
    velocities.jointVelocities = speeds.data();
    XrHandJointLocationsEXT locations{XR_TYPE_HAND_JOINT_LOCATIONS_EXT};
    locations.next = &velocities;
    locations.jointCount = XR_HAND_JOINT_COUNT_EXT;
    locations.jointLocations = joints.data();
    XrHandJointsLocateInfoEXT where{XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT};
    where.baseSpace = stage;
    where.time = 1;
    // Before the session is focused: inactive, nothing valid.
    XR_EXPECT(locate_joints(right, &where, &locations), XR_SUCCESS);
    QCOMPARE(locations.isActive, XrBool32{XR_FALSE});
    QCOMPARE(joints[XR_HAND_JOINT_PALM_EXT].locationFlags, XrSpaceLocationFlags{0});
    QVERIFY(begin_and_focus(instance, session));
    XrTime now = 0;
    XR_EXPECT(headless_frame(session, &now), XR_SUCCESS);
    where.time = now;
    // Misuse.
    where.time = 0;
    XR_EXPECT(locate_joints(right, &where, &locations), XR_ERROR_TIME_INVALID);
    where.time = now;
    locations.jointCount = 25;
    XR_EXPECT(locate_joints(right, &where, &locations), XR_ERROR_VALIDATION_FAILURE);
    locations.jointCount = XR_HAND_JOINT_COUNT_EXT;
    velocities.jointCount = 1;
    XR_EXPECT(locate_joints(right, &where, &locations), XR_ERROR_VALIDATION_FAILURE);
    velocities.jointCount = XR_HAND_JOINT_COUNT_EXT;
    locations.type = XR_TYPE_SPACE_LOCATION;
    XR_EXPECT(locate_joints(right, &where, &locations), XR_ERROR_VALIDATION_FAILURE);
    locations.type = XR_TYPE_HAND_JOINT_LOCATIONS_EXT;
    where.baseSpace = XR_NULL_HANDLE;
    XR_EXPECT(locate_joints(right, &where, &locations), XR_ERROR_HANDLE_INVALID);
    where.baseSpace = stage;
    // Both hands: every joint valid and tracked, where one frame of the recording puts it,
    // with its radius; no velocities.
    for (const auto& [tracker, side] : {std::pair{left, 0}, std::pair{right, 1}}) {
      for (XrHandJointVelocityEXT& speed : speeds)
        speed.velocityFlags = ~XrSpaceVelocityFlags{0};
      XR_EXPECT(locate_joints(tracker, &where, &locations), XR_SUCCESS);
      QCOMPARE(locations.isActive, XrBool32{XR_TRUE});
      int frames = 0;
      for (const tracking::TrackedDevices& d : expected) {
        const tracking::HandJoints& hand = d.hands[static_cast<std::size_t>(side)];
        bool all = true;
        for (std::size_t j = 0; j < XR_HAND_JOINT_COUNT_EXT; ++j)
          all = all && glm::length(position(joints[j].pose) - hand.joints[j].position_m) < 1e-5f &&
                angle_between(orientation(joints[j].pose), hand.joints[j].orientation) < 1e-3f &&
                joints[j].radius == hand.radii_m[j];
        frames += all ? 1 : 0;
      }
      QCOMPARE(frames, 1);
      for (std::size_t j = 0; j < XR_HAND_JOINT_COUNT_EXT; ++j) {
        QCOMPARE(joints[j].locationFlags,
                 XrSpaceLocationFlags{XR_SPACE_LOCATION_ORIENTATION_VALID_BIT |
                                      XR_SPACE_LOCATION_POSITION_VALID_BIT |
                                      XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT |
                                      XR_SPACE_LOCATION_POSITION_TRACKED_BIT});
        QVERIFY(joints[j].radius > 0.0f);
        QCOMPARE(speeds[j].velocityFlags, XrSpaceVelocityFlags{0});
      }
    }
    XR_EXPECT(destroy(right), XR_SUCCESS);
    XR_EXPECT(destroy(right), XR_ERROR_HANDLE_INVALID);
    XR_EXPECT(locate_joints(right, &where, &locations), XR_ERROR_HANDLE_INVALID);
    // The session takes its trackers with it.
    XR_EXPECT(xrDestroySession(session), XR_SUCCESS);
    XR_EXPECT(destroy(left), XR_ERROR_HANDLE_INVALID);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
  }

  void the_failure_switch_loses_the_session() {
    ScopedEnvironment env({{"EGOREACH_SIMXR_FAIL_AFTER_FRAMES", "5"}});
    XrInstance instance = create_instance({"XR_MND_headless"});
    XrSession session = create_headless_session(instance);
    QVERIFY(begin_and_focus(instance, session));
    int frames = 0;
    XrResult result = XR_SUCCESS;
    while (XR_SUCCEEDED(result = headless_frame(session)) && frames < 20)
      ++frames;
    QCOMPARE(result, XR_ERROR_SESSION_LOST);
    QVERIFY(frames <= 5);
    const auto states = poll_states(instance);
    QVERIFY(std::find(states.begin(), states.end(), XR_SESSION_STATE_LOSS_PENDING) != states.end());
    XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
    XR_EXPECT(xrEndSession(session), XR_ERROR_SESSION_LOST);
    XR_EXPECT(xrBeginSession(session, &begin), XR_ERROR_SESSION_LOST);
    XR_EXPECT(xrDestroySession(session), XR_SUCCESS);
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
  }

  void ends_the_session_after_the_frame_count() {
    ScopedEnvironment env({{"EGOREACH_SIMXR_FRAMES", "12"}});
    XrInstance instance = create_instance({"XR_MND_headless"});
    XrSession session = create_headless_session(instance);
    QVERIFY(begin_and_focus(instance, session));
    int frames = 0;
    std::vector<XrSessionState> states;
    while (std::find(states.begin(), states.end(), XR_SESSION_STATE_STOPPING) == states.end() &&
           frames < 100) {
      XR_EXPECT(headless_frame(session), XR_SUCCESS);
      ++frames;
      for (const XrSessionState s : poll_states(instance))
        states.push_back(s);
    }
    QVERIFY2(frames >= 10 && frames <= 12, qPrintable(QString::number(frames)));
    QCOMPARE(states,
             (std::vector<XrSessionState>{XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED,
                                          XR_SESSION_STATE_STOPPING}));
    XR_EXPECT(xrEndSession(session), XR_SUCCESS);
    QCOMPARE(poll_states(instance),
             (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING}));
    XR_EXPECT(xrDestroyInstance(instance), XR_SUCCESS);
  }
};

QTEST_GUILESS_MAIN(TestSimxrClient)
#include "test_simxr_client.moc"
