// The per-frame motion pipeline on the real poses of source_animation-boca.bvh (SPEC
// section 9: median <= 5 us per frame on one core): both hands and both feet encoded
// against the full calibrated body, distorted, decoded and solved by the limb IK. Encode,
// decode and IK are also timed separately.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/pipeline/motion_pipeline.h"

using namespace egoreach;

namespace {

struct Fixture {
  BvhMotion motion;
  BodyModel body;
  std::vector<Pose> poses;
};

const Fixture* fixture() {
  static const Fixture* loaded = []() -> const Fixture* {
    const std::string dir = EGOREACH_MOCAP_DIR;
    auto motion = read_bvh_file(dir + "/source_animation-boca.bvh");
    auto calibration = read_body_calibration_file(dir + "/source_surface.csv");
    if (!motion || !calibration)
      return nullptr;
    auto body = build_body_from_calibration(motion.value().skeleton, motion.value().pose_at(0),
                                            calibration.value());
    if (!body)
      return nullptr;
    auto* f = new Fixture{std::move(motion).value(), std::move(body).value(), {}};
    for (int i = 0; i < f->motion.frame_count; ++i)
      f->poses.push_back(f->motion.pose_at(i));
    return f;
  }();
  return loaded;
}

void BM_Pipeline_FourLimbs(benchmark::State& state) {
  const Fixture* f = fixture();
  if (!f)
    return state.SkipWithError("../shared/mocap not found");
  PipelineSettings settings;
  settings.distortion = Distortion::linear_gain(3.0);
  settings.distorted = {true, true, true, true};
  MotionPipeline pipeline(f->motion.skeleton, f->body, settings);
  Pose avatar = f->poses[0];
  std::size_t frame = 0;
  for (auto _ : state) {
    const FrameReport& report = pipeline.run(f->poses[frame], double(frame) / 120.0, avatar);
    benchmark::DoNotOptimize(report);
    frame = (frame + 1) % f->poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Pipeline_FourLimbs)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->ComputeStatistics("p50", [](const std::vector<double>& v) {
      std::vector<double> s = v;
      std::sort(s.begin(), s.end());
      return s[s.size() / 2];
    });

// With local parameters (what decoding on another body needs), or as the pipeline encodes
// (gaps, weights and world directions only).
void encode_right_hand(benchmark::State& state, bool local_parameters) {
  const Fixture* f = fixture();
  if (!f)
    return state.SkipWithError("../shared/mocap not found");
  BodyState body_state(f->body, local_parameters ? BodyState::Detail::kSurfaceAndFrames
                                                 : BodyState::Detail::kSurface);
  std::vector<RigidTransform> global(f->motion.skeleton.joint_count());
  compute_global_transforms(f->motion.skeleton, f->poses[400], global);
  body_state.update(f->body, global);
  EgocentricCoordinates coordinates;
  reserve_coordinates(f->body, coordinates);
  EgocentricParams params;
  params.local_parameters = local_parameters;
  for (auto _ : state) {
    encode_effector(f->body, body_state, Effector::kRightHand, params, coordinates);
    benchmark::DoNotOptimize(coordinates.weight.data());
  }
}
void BM_EncodeRightHand(benchmark::State& state) {
  encode_right_hand(state, true);
}
BENCHMARK(BM_EncodeRightHand);
void BM_EncodeRightHand_SamePose(benchmark::State& state) {
  encode_right_hand(state, false);
}
BENCHMARK(BM_EncodeRightHand_SamePose);

void BM_DecodeRightHand(benchmark::State& state) {
  const Fixture* f = fixture();
  if (!f)
    return state.SkipWithError("../shared/mocap not found");
  BodyState body_state(f->body);
  std::vector<RigidTransform> global(f->motion.skeleton.joint_count());
  compute_global_transforms(f->motion.skeleton, f->poses[400], global);
  body_state.update(f->body, global);
  EgocentricCoordinates coordinates;
  encode_effector(f->body, body_state, Effector::kRightHand, {}, coordinates);
  const Distortion gain = Distortion::linear_gain(3.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(decode_effector(f->body, body_state, coordinates, gain, {}));
  }
}
BENCHMARK(BM_DecodeRightHand);

void BM_LimbIk(benchmark::State& state) {
  LimbIkSolver solver;
  LimbIkGoal goal{
      {0.0f, 1.4f, 0.0f}, 0.29f, 0.25f, {0.3f, 1.2f, 0.25f}, glm::vec3(0.1f, 1.2f, -0.1f)};
  float angle = 0.0f;
  for (auto _ : state) {
    goal.goal_pos_m = {0.3f * std::cos(angle), 1.2f, 0.3f * std::sin(angle)};
    angle += 0.01f;
    benchmark::DoNotOptimize(solver.solve(goal));
  }
}
BENCHMARK(BM_LimbIk);

void body_state_update(benchmark::State& state, BodyState::Detail detail) {
  const Fixture* f = fixture();
  if (!f)
    return state.SkipWithError("../shared/mocap not found");
  BodyState body_state(f->body, detail);
  std::vector<RigidTransform> global(f->motion.skeleton.joint_count());
  compute_global_transforms(f->motion.skeleton, f->poses[400], global);
  for (auto _ : state) {
    body_state.update(f->body, global);
    benchmark::DoNotOptimize(body_state.point_pos_world_m.data());
  }
}
void BM_BodyStateUpdate(benchmark::State& state) {
  body_state_update(state, BodyState::Detail::kSurfaceAndFrames);
}
BENCHMARK(BM_BodyStateUpdate);
void BM_BodyStateUpdate_Surface(benchmark::State& state) {
  body_state_update(state, BodyState::Detail::kSurface);
}
BENCHMARK(BM_BodyStateUpdate_Surface);

}  // namespace

BENCHMARK_MAIN();
