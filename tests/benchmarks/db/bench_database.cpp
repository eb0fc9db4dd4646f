// Database benchmarks (SPEC section 9).
//   BM_RecordingWriter      one 10 s trial (900 frames of 20 joints) pushed by a "game
//                           loop" and committed by the background writer: items/s = frames
//                           per second onto the disk; max_push_us = the slowest push_frame.
//   BM_PatientList          PatientRepository::list on 10,000 patients (target < 200 ms).
//   BM_PatientProgress      TrialRepository::progress of one patient (target < 200 ms).
// On the benchmarks' clinic of bench_clinic.h (10,000 patients, 1,000,000 trials).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "bench_clinic.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/recording_writer.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using egoreach::bench::big_database;
using egoreach::bench::kPatients;

namespace {

void BM_PatientList(benchmark::State& state) {
  const Database& db = big_database();
  PatientRepository patients(db);
  const Principal who = Principal::local_operator();
  std::size_t rows = 0;
  for (auto _ : state) {
    auto list = patients.list(who);
    rows = list.value().size();
    benchmark::DoNotOptimize(rows);
  }
  state.counters["patients"] = static_cast<double>(rows);
}
BENCHMARK(BM_PatientList)->Unit(benchmark::kMillisecond);

void BM_PatientProgress(benchmark::State& state) {
  const Database& db = big_database();
  TrialRepository trials(db);
  const Principal who = Principal::local_operator();
  std::int64_t patient = 1;
  std::size_t sessions = 0;
  for (auto _ : state) {
    auto progress = trials.progress(who, patient);
    sessions = progress.value().size();
    benchmark::DoNotOptimize(sessions);
    patient = patient % kPatients + 4999;  // a different patient each time
  }
  state.counters["sessions"] = static_cast<double>(sessions);
}
BENCHMARK(BM_PatientProgress)->Unit(benchmark::kMillisecond);

void BM_RecordingWriter(benchmark::State& state) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("egoreach-bench-rec-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "rec.sqlite").string();
  auto db = Database::open(DatabaseLocation::sqlite(path));
  const Principal who = Principal::local_operator();
  PatientData bench_patient;
  bench_patient.pseudonym = "BENCH";
  const std::int64_t patient = PatientRepository(db.value()).create(who, bench_patient).value();
  auto session = SessionRepository(db.value()).start(who, patient, std::nullopt, "bench").value();
  constexpr int kFramesPerTrial = 900;  // a 10 s trial at 90 Hz
  auto writer = RecordingWriter::start(db.value().location(), who, {20, kFramesPerTrial}).value();
  std::vector<JointSample> joints(20);
  double max_push_us = 0.0;
  std::int64_t frames = 0;
  int trial_index = 0;
  for (auto _ : state) {
    // One trial from the first frame to its commit (encoding, insert, fsync): the
    // rate at which the background writer gets frames onto the disk.
    for (int f = 0; f < kFramesPerTrial; ++f) {
      joints[0].position_world_m.x = static_cast<float>(frames);
      const auto t0 = std::chrono::steady_clock::now();
      writer->push_frame(static_cast<double>(frames) / 90.0, joints);
      const auto t1 = std::chrono::steady_clock::now();
      max_push_us =
          std::max(max_push_us, std::chrono::duration<double, std::micro>(t1 - t0).count());
      ++frames;
    }
    TrialRecord trial;
    trial.session_id = session.id;
    trial.trial_index = trial_index++;
    trial.ended_at_ms = 1000;
    if (!writer->end_trial(trial).get().ok())
      state.SkipWithError("a trial failed to commit");
  }
  state.SetItemsProcessed(frames);
  state.counters["max_push_us"] = max_push_us;
  state.counters["dropped"] = static_cast<double>(writer->dropped_frames());
  writer.reset();
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RecordingWriter)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
