// CPU time of a headset frame outside the GPU (SPEC section 9: under 1 ms at 90 Hz), on an
// OpenXR runtime (the simulated one: XR_RUNTIME_JSON=<build>/bin/egoreach-simxr.json):
// - BM_HeadsetSessionFrame: whole reaching sessions through the session runner in a headless
//   OpenXR session, per frame: waiting for and beginning the frame, locating every device,
//   the patient's body from them, the motion pipeline, the game's update, the simulated
//   patient's scene, the frame's submission. The thread's CPU time, so the runtime's frame
//   pacing (the wait in xrWaitFrame) is not counted;
// - BM_FrameDrawList: what a rendered frame adds on the CPU before the GPU's work: the
//   frame's draw list (room, avatar, targets) built from the displayed body.
// The sum of the two is the frame's CPU time outside the GPU.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "framework/session_runner.h"
#include "game_registry.h"
#include "render/frame_content.h"
#include "xr/headset_clock.h"
#include "xr/headset_input.h"
#include "xr/headset_presenter.h"
#include "xr/headset_session.h"

using namespace egoreach;

namespace {

// Counts the frames the runner asks for.
class CountingClock final : public games::FrameClock {
 public:
  explicit CountingClock(games::FrameClock& inner) : inner_(inner) {}
  Result<double> next_frame_s() override {
    ++frames;
    return inner_.next_frame_s();
  }
  long long frames = 0;

 private:
  games::FrameClock& inner_;
};

class NullSink final : public games::TrialSink {
 public:
  void on_frame(const games::FrameSample&) override {}
  Status on_trial(const games::TrialResult&) override { return {}; }
  Status on_session_end(const games::SessionReport&) override { return {}; }
};

void BM_HeadsetSessionFrame(benchmark::State& state) {
  // The game's frames: the scripted patient reaches from the first frame (no calibration).
  setenv("EGOREACH_SIMXR_CALIBRATION", "0", 0);
  auto session = xr::HeadsetSession::create({});
  if (!session) {
    state.SkipWithError(session.error().c_str());
    return;
  }
  std::fprintf(stderr, "%s\n", session.value()->description().c_str());
  render::QuestionPanel panel;
  auto input = xr::HeadsetInput::create(*session.value(), panel, 1.7f, task::Handedness::kRight);
  if (!input) {
    state.SkipWithError(input.error().c_str());
    return;
  }
  xr::HeadsetPresenter presenter(*session.value(), *input.value(), panel, nullptr, nullptr);
  xr::HeadsetClock headset_clock(*session.value());
  CountingClock clock(headset_clock);
  NullSink sink;
  games::RunnerOptions options;
  options.presenter = &presenter;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    games::GameSetup setup;
    setup.body = &input.value()->body();
    setup.seed = seed++;
    auto game = games::make_game("reaching", setup);
    games::SessionRunner runner(input.value()->body(), *game.value(), *input.value(), clock, sink,
                                options);
    games::Prescription prescription;
    prescription.trials = 2;
    auto report = runner.run(prescription, task::Handedness::kRight);
    if (!report) {
      state.SkipWithError(report.error().c_str());
      break;
    }
  }
  session.value()->exit();
  state.counters["cpu_per_frame"] = benchmark::Counter(
      static_cast<double>(clock.frames), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["frames"] = static_cast<double>(clock.frames);
}
BENCHMARK(BM_HeadsetSessionFrame)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_FrameDrawList(benchmark::State& state) {
  const Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  const Pose pose = simulation::make_seated_pose(skeleton);
  const BodyModel body = std::move(build_body_from_proportions(skeleton, pose)).value();
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, pose, global);
  BodyState displayed(body);
  displayed.update(body, global);
  const render::AvatarGeometry avatar(skeleton, body);
  const render::RoomLayout room = render::room_around(body, displayed);
  games::Scene scene;
  games::SceneTarget target;
  target.position_world_m = glm::vec3(-0.1f, 1.0f, 0.35f);
  target.radius_m = 0.05f;
  target.state = games::TargetState::kShown;
  scene.targets.push_back(target);
  scene.active = 0;
  render::FrameContent content;
  content.body = &body;
  content.displayed = &displayed;
  content.avatar = global;
  content.scene = &scene;
  content.room = &room;
  render::DrawList list;
  for (auto _ : state) {
    render::build_draw_list(avatar, content, list);
    benchmark::DoNotOptimize(list.solids.data());
  }
  state.counters["solids"] = static_cast<double>(list.solids.size());
  state.counters["triangles"] = static_cast<double>(list.triangles.size() / 3);
}
BENCHMARK(BM_FrameDrawList)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
