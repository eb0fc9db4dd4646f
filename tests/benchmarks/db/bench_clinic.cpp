#include "bench_clinic.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include <sqlite3.h>

namespace egoreach::bench {

using namespace egoreach::db;

namespace {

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

}  // namespace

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

}  // namespace egoreach::bench
