// The seated upper-body solver on the real poses of source_animation-boca.bvh, replayed as
// headset and controller poses (SPEC section 9: the VR frame's CPU time outside the GPU under
// 1 ms at 90 Hz, of which this is the body reconstruction): head and grips only, with elbow,
// chest and waist trackers, and the parts alone (deriving the devices, one elbow swivel).
#include <benchmark/benchmark.h>

#include <string>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/core/tracking/upper_body_solver.h"

using namespace egoreach;
using namespace egoreach::tracking;

namespace {

struct Fixture {
  BvhMotion motion;
  std::vector<std::vector<RigidTransform>> globals;  // every frame's forward kinematics
};

const Fixture* fixture() {
  static const Fixture* loaded = []() -> const Fixture* {
    auto motion = read_bvh_file(std::string(EGOREACH_MOCAP_DIR) + "/source_animation-boca.bvh");
    if (!motion)
      return nullptr;
    auto* f = new Fixture{std::move(motion).value(), {}};
    for (int i = 0; i < f->motion.frame_count; ++i) {
      f->globals.emplace_back(f->motion.skeleton.joint_count());
      compute_global_transforms(f->motion.skeleton, f->motion.pose_at(i), f->globals.back());
    }
    return f;
  }();
  return loaded;
}

void solve_frames(benchmark::State& state, const HeadsetOptions& options) {
  const Fixture* f = fixture();
  if (!f)
    return state.SkipWithError("../shared/mocap not found");
  const Pose calibration = f->motion.pose_at(0);
  const HeadsetModel model = make_headset_model(f->motion.skeleton, calibration, options).value();
  auto solver = UpperBodySolver::create(f->motion.skeleton, calibration, model).value();
  std::vector<TrackedDevices> frames;
  for (const auto& global : f->globals)
    frames.push_back(derive_tracked_devices(f->motion.skeleton, global, model));
  Pose pose = calibration;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(&solver.solve(frames[i], pose));
    benchmark::ClobberMemory();
    i = (i + 1) % frames.size();
  }
}

void BM_UpperBodySolve_HeadAndGrips(benchmark::State& state) {
  solve_frames(state, {});
}
BENCHMARK(BM_UpperBodySolve_HeadAndGrips);

void BM_UpperBodySolve_WithTrackers(benchmark::State& state) {
  HeadsetOptions options;
  options.trackers = {true, true, true, true};
  solve_frames(state, options);
}
BENCHMARK(BM_UpperBodySolve_WithTrackers);

void BM_DeriveTrackedDevices(benchmark::State& state) {
  const Fixture* f = fixture();
  if (!f)
    return state.SkipWithError("../shared/mocap not found");
  HeadsetOptions options;
  options.trackers = {true, true, true, true};
  options.hand_tracking = true;
  const HeadsetModel model =
      make_headset_model(f->motion.skeleton, f->motion.pose_at(0), options).value();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(derive_tracked_devices(f->motion.skeleton, f->globals[i], model));
    i = (i + 1) % f->globals.size();
  }
}
BENCHMARK(BM_DeriveTrackedDevices);

void BM_ChooseElbowSwivel(benchmark::State& state) {
  SwivelInput in;
  in.wrist_m = {-0.1f, -0.2f, 0.35f};
  in.upper_m = 0.29f;
  in.lower_m = 0.25f;
  in.hand_distal = {0.0f, 0.0f, 1.0f};
  in.hand_radial = {0.0f, 1.0f, 0.0f};
  in.hand_palmar = {1.0f, 0.0f, 0.0f};
  for (auto _ : state) {
    benchmark::DoNotOptimize(choose_elbow_swivel(in));
    in.wrist_m.x = -in.wrist_m.x;  // alternate arms
  }
}
BENCHMARK(BM_ChooseElbowSwivel);

}  // namespace

BENCHMARK_MAIN();
