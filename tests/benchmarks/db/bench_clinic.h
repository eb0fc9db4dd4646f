#pragma once
// The benchmarks' clinic: 10,000 patients with 10 sessions of 10 trials each (1,000,000
// trials), generated once into $EGOREACH_BENCH_DB (default:
// /tmp/egoreach-bench-10k-1m.sqlite) and reused by every benchmark that reads it.

#include "egoreach/db/database.h"

namespace egoreach::bench {

inline constexpr int kPatients = 10'000;
inline constexpr int kSessionsPerPatient = 10;
inline constexpr int kTrialsPerSession = 10;

// The generated database, opened once for the whole program.
const db::Database& big_database();

}  // namespace egoreach::bench
