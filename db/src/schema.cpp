#include "egoreach/db/schema.h"

#include <set>
#include <string>
#include <vector>

#include "egoreach/db/row_checksums.h"
#include "motion_migration.h"
#include "sql.h"
#include "stored_checksums.h"

namespace egoreach::db {

namespace {

struct Migration {
  int version;
  std::vector<const char*> ddl;  // portable DDL, see Dialect::expand_ddl
  bool audit_guard = false;      // make audit_log append-only after the DDL
  // Converts existing rows before the migration's own transaction, in transactions of
  // its own that each leave the database consistent, so that an interrupted conversion
  // resumes at the next open.
  Status (*convert)(const Database& db, const std::string& step) = nullptr;
  // Work on the existing rows after the DDL, inside the migration's transaction.
  Status (*rows)(const Database& db, std::string_view where) = nullptr;
  // Rebuilds a table others refer to (SQLite): foreign keys off around the transaction,
  // every reference checked before the commit.
  bool rebuilds_tables = false;
};

// Foreign keys off for a table rebuild, back on however the migration ends. SQLite ignores
// the switch inside a transaction, so it brackets the migration's own.
class ForeignKeysOff {
 public:
  ForeignKeysOff(const Database& db, bool off) : db_(off ? &db : nullptr) {
    if (db_ != nullptr && !db_->dialect().foreign_keys(false).empty())
      (void)detail::run_plain(*db_, db_->dialect().foreign_keys(false), "foreign keys off");
  }
  ~ForeignKeysOff() {
    if (db_ != nullptr && !db_->dialect().foreign_keys(true).empty())
      (void)detail::run_plain(*db_, db_->dialect().foreign_keys(true), "foreign keys on");
  }
  ForeignKeysOff(const ForeignKeysOff&) = delete;
  ForeignKeysOff& operator=(const ForeignKeysOff&) = delete;

 private:
  const Database* db_;
};

// After a rebuild: every foreign key still finds its row.
Status check_foreign_keys(const Database& db, std::string_view where) {
  const std::string check = db.dialect().foreign_key_check();
  if (check.empty())
    return {};
  auto q = detail::run(db, check, {}, std::string(where) + ": foreign key check");
  if (!q)
    return make_error(q.error());
  if (q.value().next()) {
    return make_error(
        std::string(where) + ": row " + std::to_string(q.value().value(1).toLongLong()) +
        " of table " + detail::str(q.value().value(0).toString()) +
        " refers to a missing row of table " + detail::str(q.value().value(2).toString()) +
        "; the database is left at its earlier version");
  }
  return {};
}

Status convert_motion_recordings(const Database& db, const std::string& step) {
  auto report = detail::convert_legacy_recordings(db, step);
  if (!report)
    return make_error(report.error());
  return {};
}

// Version 7: the checksums of whatever recordings and details exist when it runs (of the
// bytes as stored, so of the format 2 recordings version 6 left), and the application id
// that marks the file as an EgoReach database.
Status add_row_checksums(const Database& db, std::string_view where) {
  if (Status s = detail::fill_row_checksums(db, where); !s)
    return s;
  if (const std::string stamp = db.dialect().stamp_application_id(kApplicationId); !stamp.empty()) {
    return detail::run_plain(db, stamp, where);
  }
  return {};
}

// Version 8: sessions the dashboard plans before any game process exists ('planned', then
// claimed by the game: 'active'; or 'cancelled'), sessions a stop request ended early
// ('stopped'), and what a planned session plays, fixed when it is planned. SQLite cannot
// change a CHECK: the table is rebuilt (Dialect::replace_column_check) and every row copied.
constexpr const char* kSessionsV8 = R"(CREATE TABLE {TABLE} (
  id {PK},
  patient_id {INT} NOT NULL REFERENCES patients(id),
  program_id {INT} REFERENCES programs(id),
  game {TEXT} NOT NULL,
  started_by {TEXT} NOT NULL,
  started_at_ms {INT} NOT NULL,
  ended_at_ms {INT},
  status {TEXT} NOT NULL CHECK (status IN ('planned', 'active', 'completed', 'aborted',
    'interrupted', 'stopped', 'cancelled')),
  planned_trials {INT} CHECK (planned_trials IS NULL OR planned_trials BETWEEN 1 AND 1000),
  gain_db {REAL},
  gain_policy {TEXT},
  gain_reason {TEXT}
){STRICT})";

Status add_planned_sessions(const Database& db, std::string_view where) {
  ColumnCheckChange change;
  change.table = "sessions";
  change.column = "status";
  change.check =
      "status IN ('planned', 'active', 'completed', 'aborted', 'interrupted', 'stopped', "
      "'cancelled')";
  change.table_ddl = kSessionsV8;
  change.kept_columns =
      "id, patient_id, program_id, game, started_by, started_at_ms, ended_at_ms, status";
  change.added_columns = {
      "planned_trials {INT} CHECK (planned_trials IS NULL OR planned_trials BETWEEN 1 AND 1000)",
      "gain_db {REAL}", "gain_policy {TEXT}", "gain_reason {TEXT}"};
  change.indexes = {"CREATE INDEX sessions_by_patient ON sessions(patient_id, started_at_ms)",
                    "CREATE INDEX sessions_by_status ON sessions(status)"};
  for (const std::string& sql : db.dialect().replace_column_check(change)) {
    if (Status s = detail::run_plain(db, sql, where); !s)
      return s;
  }
  return {};
}

// Never edit a released migration: add a new one. Times are milliseconds since the Unix
// epoch (UTC), lengths metres, durations seconds, gains dB; booleans are 0/1 integers.
const std::vector<Migration>& migrations() {
  static const std::vector<Migration> list = {
      {1,
       {
           R"(CREATE TABLE patients (
  id {PK},
  pseudonym {TEXT} NOT NULL UNIQUE,
  full_name {TEXT},
  birth_year {INT} CHECK (birth_year IS NULL OR (birth_year >= 1900 AND birth_year <= 2100)),
  sex {TEXT} NOT NULL DEFAULT 'unknown' CHECK (sex IN ('female', 'male', 'other', 'unknown')),
  handedness {TEXT} NOT NULL DEFAULT 'unknown'
    CHECK (handedness IN ('left', 'right', 'ambidextrous', 'unknown')),
  affected_side {TEXT} NOT NULL DEFAULT 'none'
    CHECK (affected_side IN ('left', 'right', 'both', 'none')),
  notes {TEXT} NOT NULL DEFAULT '',
  created_at_ms {INT} NOT NULL,
  updated_at_ms {INT} NOT NULL
){STRICT})",
           R"(CREATE TABLE users (
  id {PK},
  username {TEXT} NOT NULL UNIQUE,
  display_name {TEXT} NOT NULL,
  role {TEXT} NOT NULL CHECK (role IN ('administrator', 'therapist', 'patient_kiosk')),
  password_hash {TEXT} NOT NULL,
  patient_id {INT} REFERENCES patients(id),
  failed_logins {INT} NOT NULL DEFAULT 0,
  locked_until_ms {INT} NOT NULL DEFAULT 0,
  active {INT} NOT NULL DEFAULT 1,
  created_at_ms {INT} NOT NULL,
  CHECK ((role = 'patient_kiosk' AND patient_id IS NOT NULL) OR
         (role <> 'patient_kiosk' AND patient_id IS NULL))
){STRICT})",
           R"(CREATE TABLE programs (
  id {PK},
  patient_id {INT} NOT NULL REFERENCES patients(id),
  name {TEXT} NOT NULL,
  games {TEXT} NOT NULL,
  sessions_per_week {INT} NOT NULL CHECK (sessions_per_week BETWEEN 1 AND 21),
  trials_per_session {INT} NOT NULL CHECK (trials_per_session BETWEEN 1 AND 1000),
  gain_policy {TEXT} NOT NULL CHECK (gain_policy IN ('fixed', 'below_jnd', 'progressive')),
  gain_db {REAL} NOT NULL,
  min_gain_db {REAL} NOT NULL,
  max_gain_db {REAL} NOT NULL,
  active {INT} NOT NULL DEFAULT 1,
  created_at_ms {INT} NOT NULL,
  CHECK (min_gain_db <= gain_db AND gain_db <= max_gain_db)
){STRICT})",
           "CREATE INDEX programs_by_patient ON programs(patient_id)",
           R"(CREATE TABLE sessions (
  id {PK},
  patient_id {INT} NOT NULL REFERENCES patients(id),
  program_id {INT} REFERENCES programs(id),
  game {TEXT} NOT NULL,
  started_by {TEXT} NOT NULL,
  started_at_ms {INT} NOT NULL,
  ended_at_ms {INT},
  status {TEXT} NOT NULL CHECK (status IN ('active', 'completed', 'aborted', 'interrupted'))
){STRICT})",
           "CREATE INDEX sessions_by_patient ON sessions(patient_id, started_at_ms)",
           "CREATE INDEX sessions_by_status ON sessions(status)",
           R"(CREATE TABLE trials (
  id {PK},
  session_id {INT} NOT NULL REFERENCES sessions(id),
  trial_index {INT} NOT NULL CHECK (trial_index >= 0),
  started_at_ms {INT} NOT NULL,
  ended_at_ms {INT} NOT NULL,
  target_x_m {REAL} NOT NULL,
  target_y_m {REAL} NOT NULL,
  target_z_m {REAL} NOT NULL,
  gain_db {REAL} NOT NULL,
  success {INT} NOT NULL CHECK (success IN (0, 1)),
  movement_time_s {REAL},
  peak_speed_m_s {REAL},
  path_length_ratio {REAL},
  sparc {REAL},
  ldlj {REAL},
  detected {INT} CHECK (detected IS NULL OR detected IN (0, 1)),
  UNIQUE (session_id, trial_index),
  CHECK (ended_at_ms >= started_at_ms)
){STRICT})",
           R"(CREATE TABLE audit_log (
  id {PK},
  at_ms {INT} NOT NULL,
  actor_user_id {INT},
  actor {TEXT} NOT NULL,
  action {TEXT} NOT NULL,
  table_name {TEXT} NOT NULL,
  row_id {INT},
  patient_id {INT},
  details {TEXT} NOT NULL
){STRICT})",
           "CREATE INDEX audit_by_patient ON audit_log(patient_id)",
       },
       true},
      {2,
       {
           R"(CREATE TABLE calibrations (
  id {PK},
  patient_id {INT} NOT NULL REFERENCES patients(id),
  created_at_ms {INT} NOT NULL,
  shoulder_width_m {REAL} NOT NULL CHECK (shoulder_width_m > 0 AND shoulder_width_m < 1),
  left_arm_length_m {REAL} NOT NULL CHECK (left_arm_length_m > 0 AND left_arm_length_m < 1.5),
  right_arm_length_m {REAL} NOT NULL CHECK (right_arm_length_m > 0 AND right_arm_length_m < 1.5),
  eye_height_m {REAL} NOT NULL CHECK (eye_height_m > 0 AND eye_height_m < 2.5),
  jnd_db {REAL},
  body_model {TEXT} NOT NULL DEFAULT ''
){STRICT})",
           "CREATE INDEX calibrations_by_patient ON calibrations(patient_id, created_at_ms)",
           R"(CREATE TABLE staircase_runs (
  id {PK},
  patient_id {INT} NOT NULL REFERENCES patients(id),
  session_id {INT} REFERENCES sessions(id),
  method {TEXT} NOT NULL CHECK (method IN ('updown', 'psi')),
  jnd_db {REAL} NOT NULL,
  se_db {REAL},
  trial_count {INT} NOT NULL CHECK (trial_count >= 0),
  levels {TEXT} NOT NULL,
  created_at_ms {INT} NOT NULL
){STRICT})",
           "CREATE INDEX staircase_runs_by_patient ON staircase_runs(patient_id)",
           R"(CREATE TABLE motion_recordings (
  id {PK},
  trial_id {INT} NOT NULL UNIQUE REFERENCES trials(id),
  format_version {INT} NOT NULL,
  joint_count {INT} NOT NULL CHECK (joint_count > 0),
  frame_count {INT} NOT NULL CHECK (frame_count >= 0),
  data {BLOB} NOT NULL
){STRICT})",
           "CREATE INDEX trials_by_session ON trials(session_id)",
       }},
      {3,
       {
           R"(CREATE TABLE questionnaire_responses (
  id {PK},
  patient_id {INT} NOT NULL REFERENCES patients(id),
  session_id {INT} REFERENCES sessions(id),
  instrument {TEXT} NOT NULL,
  instrument_version {TEXT} NOT NULL,
  answered_at_ms {INT} NOT NULL
){STRICT})",
           "CREATE INDEX questionnaire_responses_by_patient ON questionnaire_responses(patient_id)",
           R"(CREATE TABLE questionnaire_answers (
  response_id {INT} NOT NULL REFERENCES questionnaire_responses(id),
  item {TEXT} NOT NULL,
  value {REAL} NOT NULL,
  PRIMARY KEY (response_id, item)
){STRICT})",
           R"(CREATE TABLE questionnaire_scores (
  response_id {INT} NOT NULL REFERENCES questionnaire_responses(id),
  scale {TEXT} NOT NULL,
  score {REAL} NOT NULL,
  PRIMARY KEY (response_id, scale)
){STRICT})",
           R"(CREATE TABLE clinical_assessments (
  id {PK},
  patient_id {INT} NOT NULL REFERENCES patients(id),
  instrument {TEXT} NOT NULL
    CHECK (instrument IN ('fugl_meyer_ue', 'arat', 'box_and_block')),
  side {TEXT} NOT NULL CHECK (side IN ('left', 'right')),
  score {REAL} NOT NULL CHECK (score >= 0),
  items {TEXT} NOT NULL DEFAULT '',
  assessed_at_ms {INT} NOT NULL
){STRICT})",
           "CREATE INDEX clinical_assessments_by_patient ON clinical_assessments(patient_id)",
           "ALTER TABLE patients ADD COLUMN height_m {REAL} "
           "CHECK (height_m IS NULL OR (height_m > 0.5 AND height_m < 2.5))",
       }},
      // The complete trial record as a JSON object (targets, every reach's metrics on the
      // real and displayed hands with their rules, the displayed-hand trajectory): TEXT,
      // not a JSON type, so that both backends store the exact text; NULL for older rows.
      {4,
       {
           "ALTER TABLE trials ADD COLUMN details {TEXT}",
       }},
      // A JND the calibration's answers only bound: 'below' (the JND lies below jnd_db) or
      // 'above'; NULL when the JND was located, and for every older row.
      {5,
       {
           "ALTER TABLE calibrations ADD COLUMN jnd_censored {TEXT} "
           "CHECK (jnd_censored IS NULL OR (jnd_censored IN ('below', 'above') AND jnd_db IS NOT "
           "NULL))",
           "ALTER TABLE staircase_runs ADD COLUMN jnd_censored {TEXT} "
           "CHECK (jnd_censored IS NULL OR jnd_censored IN ('below', 'above'))",
       }},
      // Motion recordings in format 2 (compact, self-verifying; motion_format.h): no DDL,
      // the rows in format 1 are converted (motion_migration.h).
      {6, {}, false, convert_motion_recordings},
      // Checksums of the stored bytes of each recording and each trial's details (SHA-256,
      // hexadecimal; details_sha256 NULL with details), see egoreach/db/row_checksums.h.
      {7,
       {
           "ALTER TABLE motion_recordings ADD COLUMN data_sha256 {TEXT}",
           "ALTER TABLE trials ADD COLUMN details_sha256 {TEXT}",
       },
       false,
       nullptr,
       &add_row_checksums},
      {8, {}, false, nullptr, &add_planned_sessions, true},
      // Instrument definitions a clinic imports (texts and translations of a built-in
      // instrument, egoreach/db/instrument_definitions.h), and the instrument version a
      // clinical assessment was scored with (NULL for older rows).
      {9,
       {
           R"(CREATE TABLE instrument_definitions (
  id {PK},
  instrument {TEXT} NOT NULL,
  instrument_version {TEXT} NOT NULL,
  definition {TEXT} NOT NULL,
  source {TEXT} NOT NULL,
  imported_at_ms {INT} NOT NULL
){STRICT})",
           "CREATE INDEX instrument_definitions_by_instrument ON "
           "instrument_definitions(instrument, instrument_version)",
           "ALTER TABLE clinical_assessments ADD COLUMN instrument_version {TEXT}",
       }},
      // Patients are archived, never deleted (archived_at_ms, NULL while active), and carry
      // the body's dimensions (metres; body_source says whether a therapist measured them
      // or a calibration recording gave them, all NULL with 'none'). Programs choose the
      // distortion function: 'uniform' (the gain policy's gain everywhere, as before),
      // 'exponential' (strength dimensionless) or 'cosine' (strength metres), both over an
      // action range; bounds as core/distortion/distortion.h and
      // core/simulation/body_dimensions.h.
      {10,
       {
           "ALTER TABLE patients ADD COLUMN archived_at_ms {INT}",
           "ALTER TABLE patients ADD COLUMN body_source {TEXT} NOT NULL DEFAULT 'none' "
           "CHECK (body_source IN ('none', 'tape', 'calibration'))",
           "ALTER TABLE patients ADD COLUMN body_calibration_file {TEXT}",
           "ALTER TABLE patients ADD COLUMN shoulder_width_m {REAL} "
           "CHECK (shoulder_width_m IS NULL OR (shoulder_width_m > 0.15 AND shoulder_width_m < "
           "0.7))",
           "ALTER TABLE patients ADD COLUMN upper_arm_m {REAL} "
           "CHECK (upper_arm_m IS NULL OR (upper_arm_m > 0.1 AND upper_arm_m < 0.55))",
           "ALTER TABLE patients ADD COLUMN forearm_m {REAL} "
           "CHECK (forearm_m IS NULL OR (forearm_m > 0.08 AND forearm_m < 0.45))",
           "ALTER TABLE programs ADD COLUMN distortion {TEXT} NOT NULL DEFAULT 'uniform' "
           "CHECK (distortion IN ('uniform', 'exponential', 'cosine'))",
           "ALTER TABLE programs ADD COLUMN strength {REAL} NOT NULL DEFAULT 0 "
           "CHECK (strength >= -10 AND strength <= 10)",
           "ALTER TABLE programs ADD COLUMN action_range_m {REAL} NOT NULL DEFAULT 0 "
           "CHECK (action_range_m >= 0 AND action_range_m <= 2)",
       }},
  };
  return list;
}

Result<int> read_version(const Database& db) {
  auto q = detail::run(db, db.dialect().read_version(), {}, "schema version");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error("schema version: no value");
  return q.value().value(0).toInt();
}

// The tables the migrations up to `version` create ("CREATE TABLE <name> (").
std::set<std::string> expected_tables(int version) {
  std::set<std::string> out;
  const std::string create = "CREATE TABLE ";
  for (const Migration& m : migrations()) {
    if (m.version > version)
      break;
    for (const char* ddl : m.ddl) {
      const std::string text(ddl);
      if (text.rfind(create, 0) == 0)
        out.insert(
            text.substr(create.size(), text.find_first_of(" (", create.size()) - create.size()));
    }
  }
  return out;
}

Result<std::set<std::string>> existing_tables(const Database& db) {
  auto q = detail::run(db, db.dialect().list_tables(), {}, "list of tables");
  if (!q)
    return make_error(q.error());
  std::set<std::string> out;
  while (q.value().next())
    out.insert(detail::str(q.value().value(0).toString()));
  if (Status s = detail::rows_read(db, q.value(), "list of tables"); !s)
    return make_error(s.error());
  out.erase("egoreach_schema_version");
  return out;
}

std::string joined(const std::set<std::string>& names, std::size_t at_most = 5) {
  std::string out;
  std::size_t n = 0;
  for (const std::string& name : names) {
    if (n == at_most)
      return out + ", ...";
    out += (n++ > 0 ? ", " : "") + name;
  }
  return out;
}

}  // namespace

int latest_schema_version() {
  return migrations().back().version;
}

std::vector<int> schema_versions() {
  std::vector<int> out;
  for (const Migration& m : migrations())
    out.push_back(m.version);
  return out;
}

Status check_egoreach_schema(const Database& db, bool allow_empty) {
  const std::string where = db.location().describe();
  auto version = db.schema_version();
  if (!version)
    return make_error(version.error());
  const int v = version.value();
  if (v > latest_schema_version()) {
    return make_error(where + ": written by a newer EgoReach (schema version " + std::to_string(v) +
                      ", this build knows up to " + std::to_string(latest_schema_version()) +
                      "); refusing to open it so that nothing is lost");
  }
  auto tables = existing_tables(db);
  if (!tables)
    return make_error(where + ": not a readable database: " + tables.error());
  if (v <= 0) {
    if (!tables.value().empty()) {
      return make_error(where + ": not an EgoReach database (no EgoReach schema version; it has " +
                        "tables " + joined(tables.value()) + ")");
    }
    if (!allow_empty) {
      return make_error(where +
                        ": an empty database, not an initialised EgoReach database (it has no "
                        "tables)");
    }
    return {};
  }
  std::set<std::string> missing;
  for (const std::string& name : expected_tables(v)) {
    if (tables.value().count(name) == 0)
      missing.insert(name);
  }
  if (!missing.empty()) {
    return make_error(where + ": not an EgoReach database (schema version " + std::to_string(v) +
                      " but no table " + joined(missing) + ")");
  }
  if (v >= kRowChecksumVersion && !db.dialect().read_application_id().empty()) {
    auto q = detail::run(db, db.dialect().read_application_id(), {}, where + ": application id");
    if (!q)
      return make_error(q.error());
    if (!q.value().next() || q.value().value(0).toLongLong() != kApplicationId) {
      return make_error(where +
                        ": not an EgoReach database (its SQLite application id is not "
                        "EgoReach's)");
    }
  }
  return {};
}

Status migrate(const Database& db, int target_version) {
  const std::string where = db.location().describe();
  if (target_version < 0 || target_version > latest_schema_version()) {
    return make_error(where + ": cannot migrate to unknown schema version " +
                      std::to_string(target_version));
  }
  for (const std::string& sql : db.dialect().version_store_setup()) {
    if (Status s = detail::run_plain(db, sql, where + ": schema version store"); !s)
      return s;
  }
  int previous = 0;  // the version the migration before this one reached
  for (const Migration& m : migrations()) {
    if (m.version > target_version)
      break;
    const std::string step = where + ": migration to schema version " + std::to_string(m.version);
    const int expected = previous;
    previous = m.version;
    if (m.convert != nullptr) {
      // A hint read outside a transaction: the transaction below checks again.
      const auto current = read_version(db);
      if (!current)
        return make_error(step + ": " + current.error());
      if (current.value() == expected) {
        if (Status s = m.convert(db, step); !s)
          return s;
      }
    }
    const ForeignKeysOff keys_off(db, m.rebuilds_tables);
    auto tx = detail::WriteTransaction::begin(db, step);
    if (!tx)
      return make_error(tx.error());
    if (const std::string lock = db.dialect().lock_for_migration(); !lock.empty()) {
      if (Status s = detail::run_plain(db, lock, step); !s)
        return s;
    }
    // Read inside the transaction: another process may have migrated meanwhile.
    const auto current = read_version(db);
    if (!current)
      return make_error(step + ": " + current.error());
    if (current.value() > latest_schema_version()) {
      return make_error(where + ": schema version " + std::to_string(current.value()) +
                        " is newer than this build supports (" +
                        std::to_string(latest_schema_version()) + ")");
    }
    if (current.value() >= m.version)
      continue;
    if (current.value() != expected) {
      return make_error(step + ": found version " + std::to_string(current.value()) +
                        ", expected " + std::to_string(expected));
    }
    for (const char* ddl : m.ddl) {
      if (Status s = detail::run_plain(db, db.dialect().expand_ddl(ddl), step); !s)
        return s;
    }
    if (m.audit_guard) {
      for (const std::string& sql : db.dialect().append_only_guard("audit_log")) {
        if (Status s = detail::run_plain(db, sql, step + ": audit_log guard"); !s)
          return s;
      }
    }
    if (m.rows != nullptr) {
      if (Status s = m.rows(db, step); !s)
        return s;
    }
    if (m.rebuilds_tables) {
      if (Status s = check_foreign_keys(db, step); !s)
        return s;
    }
    if (Status s = detail::run_plain(db, db.dialect().write_version(m.version), step); !s) {
      return s;
    }
    if (Status s = tx.value().commit(); !s)
      return s;
  }
  return {};
}

}  // namespace egoreach::db
