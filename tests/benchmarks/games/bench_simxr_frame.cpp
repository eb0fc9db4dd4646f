// The simulated OpenXR runtime's own CPU time per frame (SPEC section 9 budgets 1 ms for
// the whole frame outside the GPU): what an application's frame asks of it, through the
// standard loader, on a headless session: xrWaitFrame, xrBeginFrame, xrEndFrame, xrSyncActions,
// the head, both grips and both aims located in STAGE, both eyes located, and the scripted
// patient's scene set. The display runs at 1000 Hz so that pacing does not stretch the run;
// the CPU time (all of the process's threads) excludes the paced sleep. Run with the scripted
// patient (default) or a BVH replay (EGOREACH_MOCAP_DIR's recording).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "egoreach/simxr/simulated_patient_ext.h"
#include "xr_test_client.h"

using namespace egoreach::test;

namespace {

struct Client {
  XrInstance instance = XR_NULL_HANDLE;
  XrSession session = XR_NULL_HANDLE;
  XrActionSet set = XR_NULL_HANDLE;
  XrAction grip = XR_NULL_HANDLE, aim = XR_NULL_HANDLE;
  XrSpace stage = XR_NULL_HANDLE, view = XR_NULL_HANDLE;
  XrSpace hands[4] = {};  // grip left, grip right, aim left, aim right
  PFN_xrSetSimulatedPatientSceneEGOREACH set_scene = nullptr;
};

XrAction pose_action(XrActionSet set, const char* name, const XrPath* hands) {
  XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
  std::strcpy(info.actionName, name);
  std::strcpy(info.localizedActionName, name);
  info.actionType = XR_ACTION_TYPE_POSE_INPUT;
  info.countSubactionPaths = 2;
  info.subactionPaths = hands;
  XrAction action = XR_NULL_HANDLE;
  xrCreateAction(set, &info, &action);
  return action;
}

XrSpace space_of(XrSession session, XrAction action, XrPath hand) {
  XrActionSpaceCreateInfo info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
  info.action = action;
  info.subactionPath = hand;
  info.poseInActionSpace.orientation.w = 1.0f;
  XrSpace space = XR_NULL_HANDLE;
  xrCreateActionSpace(session, &info, &space);
  return space;
}

XrSpace reference(XrSession session, XrReferenceSpaceType type) {
  XrReferenceSpaceCreateInfo info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  info.referenceSpaceType = type;
  info.poseInReferenceSpace.orientation.w = 1.0f;
  XrSpace space = XR_NULL_HANDLE;
  xrCreateReferenceSpace(session, &info, &space);
  return space;
}

// A focused headless session with grip and aim actions bound on the simple controller; an
// empty error on success.
std::string open(Client& c) {
  c.instance = create_instance({"XR_MND_headless", "XR_EGOREACH_simulated_patient"});
  if (c.instance == XR_NULL_HANDLE)
    return "no instance (XR_RUNTIME_JSON)";
  c.set_scene = instance_function<PFN_xrSetSimulatedPatientSceneEGOREACH>(
      c.instance, "xrSetSimulatedPatientSceneEGOREACH");
  c.session = create_headless_session(c.instance);
  if (c.session == XR_NULL_HANDLE || c.set_scene == nullptr)
    return "no headless session";
  const XrPath hands[2] = {path(c.instance, "/user/hand/left"),
                           path(c.instance, "/user/hand/right")};
  XrActionSetCreateInfo set_info{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::strcpy(set_info.actionSetName, "play");
  std::strcpy(set_info.localizedActionSetName, "Play");
  xrCreateActionSet(c.instance, &set_info, &c.set);
  c.grip = pose_action(c.set, "grip", hands);
  c.aim = pose_action(c.set, "aim", hands);
  const XrActionSuggestedBinding bindings[] = {
      {c.grip, path(c.instance, "/user/hand/left/input/grip/pose")},
      {c.grip, path(c.instance, "/user/hand/right/input/grip/pose")},
      {c.aim, path(c.instance, "/user/hand/left/input/aim/pose")},
      {c.aim, path(c.instance, "/user/hand/right/input/aim/pose")}};
  XrInteractionProfileSuggestedBinding suggested{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
  suggested.interactionProfile = path(c.instance, "/interaction_profiles/khr/simple_controller");
  suggested.countSuggestedBindings = 4;
  suggested.suggestedBindings = bindings;
  XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  attach.countActionSets = 1;
  attach.actionSets = &c.set;
  if (XR_FAILED(xrSuggestInteractionProfileBindings(c.instance, &suggested)) ||
      XR_FAILED(xrAttachSessionActionSets(c.session, &attach)))
    return "bindings refused";
  c.stage = reference(c.session, XR_REFERENCE_SPACE_TYPE_STAGE);
  c.view = reference(c.session, XR_REFERENCE_SPACE_TYPE_VIEW);
  for (int hand = 0; hand < 2; ++hand) {
    c.hands[hand] = space_of(c.session, c.grip, hands[hand]);
    c.hands[2 + hand] = space_of(c.session, c.aim, hands[hand]);
  }
  if (!wait_for_state(c.instance, c.session, XR_SESSION_STATE_READY, false))
    return "never READY";
  XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
  begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  if (XR_FAILED(xrBeginSession(c.session, &begin)) ||
      !wait_for_state(c.instance, c.session, XR_SESSION_STATE_FOCUSED, true))
    return "never FOCUSED";
  return {};
}

// One application frame's calls to the runtime; false when one fails.
bool frame(Client& c, XrSimulatedPatientSceneEGOREACH& scene) {
  XrFrameState state{XR_TYPE_FRAME_STATE};
  if (XR_FAILED(xrWaitFrame(c.session, nullptr, &state)) ||
      XR_FAILED(xrBeginFrame(c.session, nullptr)))
    return false;
  XrActiveActionSet active{c.set, XR_NULL_PATH};
  XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  if (XR_FAILED(xrSyncActions(c.session, &sync)))
    return false;
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  if (XR_FAILED(xrLocateSpace(c.view, c.stage, state.predictedDisplayTime, &location)))
    return false;
  for (XrSpace hand : c.hands)
    if (XR_FAILED(xrLocateSpace(hand, c.stage, state.predictedDisplayTime, &location)))
      return false;
  XrViewLocateInfo locate{XR_TYPE_VIEW_LOCATE_INFO};
  locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  locate.displayTime = state.predictedDisplayTime;
  locate.space = c.stage;
  XrViewState view_state{XR_TYPE_VIEW_STATE};
  XrView eyes[2] = {{XR_TYPE_VIEW}, {XR_TYPE_VIEW}};
  uint32_t count = 0;
  if (XR_FAILED(xrLocateViews(c.session, &locate, &view_state, 2, &count, eyes)))
    return false;
  scene.time = state.predictedDisplayTime;
  if (XR_FAILED(c.set_scene(c.session, &scene)))
    return false;
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.displayTime = state.predictedDisplayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  return XR_SUCCEEDED(xrEndFrame(c.session, &end));
}

void run(benchmark::State& state, const char* motion) {
  // An empty EGOREACH_SIMXR_MOTION is no replay.
  const ScopedEnvironment env({{"EGOREACH_SIMXR_REFRESH_HZ", "1000"},
                               {"EGOREACH_SIMXR_MOTION", motion != nullptr ? motion : ""}});
  Client c;
  if (const std::string why = open(c); !why.empty()) {
    destroy_last_instance();
    return state.SkipWithError(why.c_str());
  }
  // A target 40 cm in front of the chest, changed every 200 frames (a reach each time).
  XrSimulatedPatientSceneEGOREACH scene{XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH};
  scene.space = c.stage;
  scene.targetActive = XR_TRUE;
  scene.targetRadius = 0.04f;
  std::int64_t frames = 0;
  for (auto _ : state) {
    if (frames % 200 == 0) {
      ++scene.targetSerial;
      scene.targetPosition = {(scene.targetSerial % 2 == 0) ? 0.15f : -0.15f, 1.0f, -0.4f};
    }
    if (!frame(c, scene)) {
      state.SkipWithError("a frame failed");
      break;
    }
    ++frames;
  }
  state.SetItemsProcessed(frames);
  xrDestroyInstance(c.instance);
}

void BM_SimxrFrame_ScriptedPatient(benchmark::State& state) {
  run(state, nullptr);
}
BENCHMARK(BM_SimxrFrame_ScriptedPatient)->MeasureProcessCPUTime()->Unit(benchmark::kMicrosecond);

void BM_SimxrFrame_BvhReplay(benchmark::State& state) {
  static const std::string motion = std::string(EGOREACH_MOCAP_DIR) + "/source_animation-boca.bvh";
  run(state, motion.c_str());
}
BENCHMARK(BM_SimxrFrame_BvhReplay)->MeasureProcessCPUTime()->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  // The build's simulated runtime unless another is named.
  setenv("XR_RUNTIME_JSON", EGOREACH_SIMXR_MANIFEST, 0);
  setenv("EGOREACH_SIMXR_QUIET", "1", 0);
  setenv("EGOREACH_SIMXR_CALIBRATION", "0", 0);  // the game's frames, not the postures'
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
