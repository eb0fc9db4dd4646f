// Database benchmarks (SPEC section 9).
//   BM_RecordingWriter      one 10 s trial (900 frames of 20 joints) pushed by a "game
//                           loop" and committed by the background writer: items/s = frames
//                           per second onto the disk; max_push_us = the slowest push_frame.
//   BM_PatientList          PatientRepository::list on 10,000 patients (target < 200 ms).
//   BM_PatientProgress      TrialRepository::progress of one patient (target < 200 ms).
// The 10,000-patient / 1,000,000-trial database is generated once into
// $EGOREACH_BENCH_DB (default: /tmp/egoreach-bench-10k-1m.sqlite) and reused.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>

#include <sqlite3.h>

#include "egoreach/db/patients.h"
#include "egoreach/db/recording_writer.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;

namespace {

constexpr int kPatients = 10'000;
constexpr int kSessionsPerPatient = 10;
constexpr int kTrialsPerSession = 10;

std::string bench_db_path() {
  const char* env = std::getenv("EGOREACH_BENCH_DB");
  return env != nullptr && *env != '\0' ? env : "/tmp/egoreach-bench-10k-1m.sqlite";
}

void exec(sqlite3* db, const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::fprintf(stderr, "bench: %s: %s\n", sql, err);
    std::exit(1);
  }
}

// Bulk generation through the C API: the repositories' one-transaction-per-trial path
// would take hours for a million rows and is not what is measured here.
void generate(const std::string& path) {
  {
    auto db = Database::open(DatabaseLocation::sqlite(path));
    if (!db) {
      std::fprintf(stderr, "bench: %s\n", db.error().c_str());
      std::exit(1);
    }
  }
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  exec(db, "PRAGMA foreign_keys = ON");
  exec(db, "BEGIN");
  sqlite3_stmt* patient = nullptr;
  sqlite3_stmt* session = nullptr;
  sqlite3_stmt* trial = nullptr;
  sqlite3_prepare_v2(db,
                     "INSERT INTO patients (id, pseudonym, affected_side, created_at_ms, "
                     "updated_at_ms) VALUES (?, ?, ?, 0, 0)",
                     -1, &patient, nullptr);
  sqlite3_prepare_v2(
      db,
      "INSERT INTO sessions (id, patient_id, game, started_by, started_at_ms, "
      "ended_at_ms, status) VALUES (?, ?, 'reach-targets', 'bench', ?, ?, 'completed')",
      -1, &session, nullptr);
  sqlite3_prepare_v2(db,
                     "INSERT INTO trials (session_id, trial_index, started_at_ms, ended_at_ms, "
                     "target_x_m, target_y_m, target_z_m, gain_db, success, movement_time_s, "
                     "peak_speed_m_s) VALUES (?, ?, ?, ?, 0.1, 1.2, 0.4, ?, ?, ?, ?)",
                     -1, &trial, nullptr);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::int64_t session_id = 0;
  for (int p = 1; p <= kPatients; ++p) {
    char pseudonym[16];
    std::snprintf(pseudonym, sizeof pseudonym, "P%05d", p);
    sqlite3_bind_int(patient, 1, p);
    sqlite3_bind_text(patient, 2, pseudonym, -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(patient, 3, p % 2 == 0 ? "left" : "right", -1, SQLITE_STATIC);
    sqlite3_step(patient);
    sqlite3_reset(patient);
    for (int s = 0; s < kSessionsPerPatient; ++s) {
      ++session_id;
      const std::int64_t t0 = 1'700'000'000'000LL + s * 86'400'000LL;
      sqlite3_bind_int64(session, 1, session_id);
      sqlite3_bind_int(session, 2, p);
      sqlite3_bind_int64(session, 3, t0);
      sqlite3_bind_int64(session, 4, t0 + 600'000);
      sqlite3_step(session);
      sqlite3_reset(session);
      for (int t = 0; t < kTrialsPerSession; ++t) {
        sqlite3_bind_int64(trial, 1, session_id);
        sqlite3_bind_int(trial, 2, t);
        sqlite3_bind_int64(trial, 3, t0 + t * 10'000);
        sqlite3_bind_int64(trial, 4, t0 + t * 10'000 + 1500);
        sqlite3_bind_double(trial, 5, 3.0 * u(rng));
        sqlite3_bind_int(trial, 6, u(rng) < 0.7 ? 1 : 0);
        sqlite3_bind_double(trial, 7, 1.0 + u(rng));
        sqlite3_bind_double(trial, 8, 0.4 + 0.5 * u(rng));
        if (sqlite3_step(trial) != SQLITE_DONE) {
          std::fprintf(stderr, "bench: insert trial: %s\n", sqlite3_errmsg(db));
          std::exit(1);
        }
        sqlite3_reset(trial);
      }
    }
  }
  sqlite3_finalize(patient);
  sqlite3_finalize(session);
  sqlite3_finalize(trial);
  exec(db, "COMMIT");
  exec(db, "ANALYZE");
  sqlite3_close(db);
}

const Database& big_database() {
  static Database* db = [] {
    const std::string path = bench_db_path();
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "bench: generating %s (%d patients, %d trials)...\n", path.c_str(),
                   kPatients, kPatients * kSessionsPerPatient * kTrialsPerSession);
      generate(path);
    }
    auto opened = Database::open(DatabaseLocation::sqlite(path));
    if (!opened) {
      std::fprintf(stderr, "bench: %s\n", opened.error().c_str());
      std::exit(1);
    }
    return new Database(std::move(opened.value()));
  }();
  return *db;
}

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
