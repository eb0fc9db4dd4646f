#pragma once
// The schema and its ordered migrations. Version N is reached by applying migrations
// 1..N in order, each in one transaction that also records the new version, so an
// interrupted migration leaves the previous version intact. Versions:
//   1  patients, users (accounts and roles), programs (prescriptions), sessions, trials,
//      the append-only audit log
//   2  calibrations (body dimensions, JND), staircase runs, motion recordings
//   3  questionnaire responses (answers, scores), clinical assessments, patient height
//   4  trial details (JSON: targets, every reach's real and displayed metrics, their rules)
//   5  censored JNDs: calibrations.jnd_censored and staircase_runs.jnd_censored
//   6  motion recordings converted to format 2 (compact, self-verifying), in batches of
//      their own before the version's transaction (an interrupted conversion resumes)
//   7  checksums of each motion recording and each trial's details (row_checksums.h);
//      the SQLite application id
//   8  imported instrument definitions (instrument_definitions.h); the instrument version
//      of each clinical assessment

#include <cstdint>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"

namespace egoreach::db {

// PRAGMA application_id of an EgoReach SQLite file from version 7 on ("EgRe").
inline constexpr std::int32_t kApplicationId = 0x45675265;

int latest_schema_version();
// Every version a migration reaches, in order (1, 2, ...).
std::vector<int> schema_versions();

// Ok when `db` holds an EgoReach database of a version this build knows (every table its
// migrations create is there; from version 7 on SQLite, the application id), or, when
// `allow_empty`, no tables at all (a database to initialise). The error names the
// database and what is wrong: newer, empty, not EgoReach's.
Status check_egoreach_schema(const Database& db, bool allow_empty);

// Migrates from the current version up to `target_version` (<= latest). A database
// whose version is above latest_schema_version() is refused: it comes from a newer build.
Status migrate(const Database& db, int target_version);

}  // namespace egoreach::db
