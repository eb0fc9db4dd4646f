// Motion recording format (SPEC section 9: at most 4 kB per second of 90 Hz motion,
// decoded at least 100 times faster than real time), on the real capture
// source_animation-boca.bvh (30 joints, every one with translation channels) resampled
// to 90 Hz, and at its own 120 Hz:
//   BM_DecodeMotion/<rate>  decode_motion_recording of the whole recording (checksum,
//                           decompression, every joint of every frame to the world
//                           frame): realtime_x = seconds of motion decoded per second.
//   BM_EncodeMotion/<rate>  MotionEncoder over every frame, then take().
// Counters: bytes_per_s = the encoded size per second of motion; frames = items.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/db/motion_format.h"
#include "motion_test_support.h"

using namespace egoreach;
using namespace egoreach::db;

namespace {

const testing::WorldMotion& boca(int rate_hz) {
  static std::map<int, testing::WorldMotion> cache;
  auto it = cache.find(rate_hz);
  if (it != cache.end())
    return it->second;
  const std::string path = std::string(EGOREACH_MOCAP_DIR) + "/source_animation-boca.bvh";
  auto bvh = read_bvh_file(path);
  if (!bvh) {
    std::fprintf(stderr, "bench: %s\n", bvh.error().c_str());
    std::exit(1);
  }
  testing::WorldMotion motion = rate_hz == 120
                                    ? testing::world_motion(bvh.value())
                                    : testing::resampled_world_motion(bvh.value(), rate_hz);
  return cache.emplace(rate_hz, std::move(motion)).first->second;
}

std::string encode(const testing::WorldMotion& motion) {
  MotionEncoder encoder(motion.skeleton);
  for (const MotionFrame& f : motion.frames)
    encoder.add(f.time_s, f.joints);
  return encoder.take();
}

void BM_DecodeMotion(benchmark::State& state) {
  const testing::WorldMotion& motion = boca(static_cast<int>(state.range(0)));
  const std::string blob = encode(motion);
  for (auto _ : state) {
    auto decoded = decode_motion_recording(blob);
    if (!decoded)
      state.SkipWithError(decoded.error().c_str());
    benchmark::DoNotOptimize(decoded);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * motion.frames.size()));
  state.counters["realtime_x"] = benchmark::Counter(
      motion.duration_s() * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes_per_s"] = static_cast<double>(blob.size()) / motion.duration_s();
}
BENCHMARK(BM_DecodeMotion)->Arg(90)->Arg(120)->Unit(benchmark::kMillisecond);

void BM_EncodeMotion(benchmark::State& state) {
  const testing::WorldMotion& motion = boca(static_cast<int>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string blob = encode(motion);
    bytes = blob.size();
    benchmark::DoNotOptimize(blob.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * motion.frames.size()));
  state.counters["realtime_x"] = benchmark::Counter(
      motion.duration_s() * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes_per_s"] = static_cast<double>(bytes) / motion.duration_s();
}
BENCHMARK(BM_EncodeMotion)->Arg(90)->Arg(120)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
