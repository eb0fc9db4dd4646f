#include "egoreach/db/trials.h"

#include <cmath>

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include "egoreach/db/audit_log.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/row_checksums.h"
#include "sql.h"
#include "stored_checksums.h"

namespace egoreach::db {

namespace {

constexpr const char* kColumns =
    "t.id, t.session_id, t.trial_index, t.started_at_ms, t.ended_at_ms, t.target_x_m, "
    "t.target_y_m, t.target_z_m, t.gain_db, t.success, t.movement_time_s, t.peak_speed_m_s, "
    "t.path_length_ratio, t.sparc, t.ldlj, t.detected, t.details";

// The columns to select: kColumns, then the details checksum from schema version 7 on.
struct TrialColumns {
  std::string sql;
  bool checksummed = false;
};
Result<TrialColumns> trial_columns(const Database& db) {
  auto checksums = detail::has_row_checksums(db);
  if (!checksums)
    return make_error(checksums.error());
  if (!checksums.value())
    return TrialColumns{kColumns, false};
  return TrialColumns{std::string(kColumns) + ", t.details_sha256", true};
}

Trial read_trial(const QSqlQuery& r) {
  Trial t;
  t.id = r.value(0).toLongLong();
  TrialRecord& x = t.record;
  x.session_id = r.value(1).toLongLong();
  x.trial_index = r.value(2).toInt();
  x.started_at_ms = r.value(3).toLongLong();
  x.ended_at_ms = r.value(4).toLongLong();
  x.target_pos_world_m = {r.value(5).toDouble(), r.value(6).toDouble(), r.value(7).toDouble()};
  x.gain_db = r.value(8).toDouble();
  x.success = r.value(9).toLongLong() != 0;
  x.movement_time_s = detail::opt_real(r.value(10));
  x.peak_speed_m_s = detail::opt_real(r.value(11));
  x.path_length_ratio = detail::opt_real(r.value(12));
  x.sparc = detail::opt_real(r.value(13));
  x.ldlj = detail::opt_real(r.value(14));
  if (!r.value(15).isNull())
    x.detected = r.value(15).toLongLong() != 0;
  x.details_json = detail::opt_text(r.value(16));
  return t;
}

// The patient and status of a session, for the role check.
Result<std::pair<std::int64_t, std::string>> session_owner(const Database& db,
                                                           std::int64_t session_id,
                                                           std::string_view where) {
  auto q = detail::run(db, "SELECT patient_id, status FROM sessions WHERE id = ?",
                       {QVariant(static_cast<qlonglong>(session_id))}, where);
  if (!q)
    return make_error(q.error());
  if (!q.value().next()) {
    return make_error(std::string(where) + ": no session " + std::to_string(session_id));
  }
  auto out = std::make_pair(static_cast<std::int64_t>(q.value().value(0).toLongLong()),
                            detail::str(q.value().value(1).toString()));
  q.value().finish();
  return out;
}

// Every row of a trial query (kColumns then the details checksum), each one's details
// verified: a damaged row is an error naming it, never a trial left out or returned wrong.
Result<std::vector<Trial>> read_verified_trials(const Database& db, QSqlQuery& q, bool checksummed,
                                                std::string_view where) {
  std::vector<Trial> out;
  while (q.next()) {
    Trial t = read_trial(q);
    if (checksummed) {
      const QVariant details = q.value(16);
      if (auto problem = detail::checksum_problem(details.toString().toUtf8(), details.isNull(),
                                                  q.value(17), "details")) {
        return detail::damaged_row(db,
                                   {"trials", t.id, std::nullopt, t.record.session_id, *problem});
      }
    }
    out.push_back(std::move(t));
  }
  if (Status s = detail::rows_read(db, q, where); !s)
    return make_error(s.error());
  return out;
}

bool finite_or_empty(const std::optional<double>& v) {
  return !v || std::isfinite(*v);
}

}  // namespace

Status validate_trial(const TrialRecord& t) {
  const std::string where = "trial " + std::to_string(t.trial_index) + " of session " +
                            std::to_string(t.session_id) + ": ";
  if (t.trial_index < 0)
    return make_error(where + "field trial_index is negative");
  if (t.ended_at_ms < t.started_at_ms)
    return make_error(where + "field ended_at_ms is before started_at_ms");
  if (!std::isfinite(t.gain_db))
    return make_error(where + "field gain_db is not finite");
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(t.target_pos_world_m[i]))
      return make_error(where + "field target_pos_world_m is not finite");
  }
  if (!finite_or_empty(t.movement_time_s) || (t.movement_time_s && *t.movement_time_s < 0)) {
    return make_error(where + "field movement_time_s must be finite and >= 0");
  }
  if (!finite_or_empty(t.peak_speed_m_s) || (t.peak_speed_m_s && *t.peak_speed_m_s < 0)) {
    return make_error(where + "field peak_speed_m_s must be finite and >= 0");
  }
  if (!finite_or_empty(t.path_length_ratio) ||
      (t.path_length_ratio && *t.path_length_ratio < 1.0)) {
    return make_error(where + "field path_length_ratio must be finite and >= 1");
  }
  if (!finite_or_empty(t.sparc) || !finite_or_empty(t.ldlj)) {
    return make_error(where + "fields sparc and ldlj must be finite");
  }
  if (t.details_json) {
    QJsonParseError parse{};
    const QJsonDocument doc = QJsonDocument::fromJson(
        QByteArray(t.details_json->data(), static_cast<qsizetype>(t.details_json->size())), &parse);
    if (parse.error != QJsonParseError::NoError) {
      return make_error(
          where + "field details_json is not valid JSON: " + detail::str(parse.errorString()) +
          " at offset " + std::to_string(parse.offset));
    }
    if (!doc.isObject())
      return make_error(where + "field details_json is not a JSON object");
  }
  return {};
}

Result<std::int64_t> TrialRepository::commit(const Principal& who, const TrialRecord& trial,
                                             const std::optional<MotionBlob>& motion) {
  if (Status s = validate_trial(trial); !s)
    return make_error(s.error());
  const std::string where = "table trials: commit";
  // The column says what the blob says it is, so that the migration to schema version 6
  // finds every format 1 recording.
  const std::optional<std::uint16_t> format =
      motion ? motion_format_version(motion->bytes) : std::nullopt;
  if (motion && !format)
    return make_error(where + ": field motion is not a motion recording (no EGMO header)");
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  auto owner = session_owner(db_, trial.session_id, where);
  if (!owner)
    return make_error(owner.error());
  if (Status s = require_patient_access(who, owner.value().first, "record a trial"); !s) {
    return make_error(s.error());
  }
  if (owner.value().second != "active") {
    return make_error(where + ": session " + std::to_string(trial.session_id) + " is " +
                      owner.value().second + ", not active");
  }
  // Older schemas (a database being built at an earlier version) have no checksum columns.
  auto checksummed = detail::has_row_checksums(db_);
  if (!checksummed)
    return make_error(checksummed.error());
  std::vector<QVariant> binds = {
      QVariant(static_cast<qlonglong>(trial.session_id)),
      QVariant(trial.trial_index),
      QVariant(static_cast<qlonglong>(trial.started_at_ms)),
      QVariant(static_cast<qlonglong>(trial.ended_at_ms)),
      QVariant(trial.target_pos_world_m.x),
      QVariant(trial.target_pos_world_m.y),
      QVariant(trial.target_pos_world_m.z),
      QVariant(trial.gain_db),
      QVariant(trial.success ? 1 : 0),
      detail::opt(trial.movement_time_s),
      detail::opt(trial.peak_speed_m_s),
      detail::opt(trial.path_length_ratio),
      detail::opt(trial.sparc),
      detail::opt(trial.ldlj),
      trial.detected ? QVariant(*trial.detected ? 1 : 0) : detail::null_int(),
      detail::opt(trial.details_json)};
  if (checksummed.value())
    binds.push_back(detail::checksum_value(trial.details_json));
  auto id = detail::insert_returning_id(
      db_,
      std::string("INSERT INTO trials (session_id, trial_index, started_at_ms, ended_at_ms, "
                  "target_x_m, target_y_m, target_z_m, gain_db, success, movement_time_s, "
                  "peak_speed_m_s, path_length_ratio, sparc, ldlj, detected, details") +
          (checksummed.value() ? ", details_sha256) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                                 "?, ?, ?, ?, ?)"
                               : ") VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
      binds, where);
  if (!id)
    return make_error(id.error());
  if (motion) {
    const QByteArray data(motion->bytes.data(), static_cast<qsizetype>(motion->bytes.size()));
    std::vector<QVariant> values = {QVariant(static_cast<qlonglong>(id.value())),
                                    QVariant(static_cast<int>(format.value_or(0))),
                                    QVariant(motion->joint_count), QVariant(motion->frame_count),
                                    QVariant(data)};
    if (checksummed.value())
      values.push_back(detail::checksum_value(data));
    auto m = detail::run(db_,
                         std::string("INSERT INTO motion_recordings (trial_id, format_version, "
                                     "joint_count, frame_count, data") +
                             (checksummed.value() ? ", data_sha256) VALUES (?, ?, ?, ?, ?, ?)"
                                                  : ") VALUES (?, ?, ?, ?, ?)"),
                         values, "table motion_recordings: commit");
    if (!m)
      return make_error(m.error());
  }
  AuditLog audit(db_);
  if (Status s = audit.append(who, "insert", "trials", id.value(), owner.value().first,
                              "trial " + std::to_string(trial.trial_index) + " of session " +
                                  std::to_string(trial.session_id));
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Result<std::vector<Trial>> TrialRepository::list_for_session(const Principal& who,
                                                             std::int64_t session_id) const {
  const std::string where = "table trials: list";
  auto owner = session_owner(db_, session_id, where);
  if (!owner)
    return make_error(owner.error());
  if (Status s = require_patient_access(who, owner.value().first, "read the trials"); !s) {
    return make_error(s.error());
  }
  auto columns = trial_columns(db_);
  if (!columns)
    return make_error(columns.error());
  auto q = detail::run(db_,
                       "SELECT " + columns.value().sql +
                           " FROM trials t WHERE t.session_id = ? ORDER BY t.trial_index",
                       {QVariant(static_cast<qlonglong>(session_id))}, where);
  if (!q)
    return make_error(q.error());
  return read_verified_trials(db_, q.value(), columns.value().checksummed, where);
}

Result<std::vector<Trial>> TrialRepository::list_for_patient(const Principal& who,
                                                             std::int64_t patient_id) const {
  if (Status s = require_patient_access(who, patient_id, "read the trials"); !s) {
    return make_error(s.error());
  }
  auto columns = trial_columns(db_);
  if (!columns)
    return make_error(columns.error());
  auto q = detail::run(db_,
                       "SELECT " + columns.value().sql +
                           " FROM trials t JOIN sessions s ON s.id = t.session_id "
                           "WHERE s.patient_id = ? ORDER BY s.started_at_ms, s.id, t.trial_index",
                       {QVariant(static_cast<qlonglong>(patient_id))}, "table trials: list");
  if (!q)
    return make_error(q.error());
  return read_verified_trials(db_, q.value(), columns.value().checksummed, "table trials: list");
}

Result<std::optional<MotionBlob>> TrialRepository::motion(const Principal& who,
                                                          std::int64_t trial_id) const {
  const std::string where = "table motion_recordings: read";
  auto checksummed = detail::has_row_checksums(db_);
  if (!checksummed)
    return make_error(checksummed.error());
  auto q = detail::run(db_,
                       std::string("SELECT s.patient_id, m.joint_count, m.frame_count, m.data, "
                                   "m.id, t.session_id, ") +
                           (checksummed.value() ? "m.data_sha256" : "NULL") +
                           " FROM trials t JOIN sessions s ON s.id = t.session_id "
                           "LEFT JOIN motion_recordings m ON m.trial_id = t.id WHERE t.id = ?",
                       {QVariant(static_cast<qlonglong>(trial_id))}, where);
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error(where + ": no trial " + std::to_string(trial_id));
  if (Status s = require_patient_access(who, q.value().value(0).toLongLong(), "read the motion");
      !s) {
    return make_error(s.error());
  }
  if (q.value().value(4).isNull())
    return std::optional<MotionBlob>();
  MotionBlob blob;
  blob.joint_count = q.value().value(1).toInt();
  blob.frame_count = q.value().value(2).toInt();
  const QByteArray bytes = q.value().value(3).toByteArray();
  if (checksummed.value()) {
    if (auto problem = detail::checksum_problem(bytes, q.value().value(3).isNull(),
                                                q.value().value(6), "data")) {
      return detail::damaged_row(db_, {"motion_recordings", q.value().value(4).toLongLong(),
                                       trial_id, q.value().value(5).toLongLong(), *problem});
    }
  }
  blob.bytes.assign(bytes.constData(), static_cast<std::size_t>(bytes.size()));
  return std::optional<MotionBlob>(std::move(blob));
}

Result<std::vector<SessionProgress>> TrialRepository::progress(const Principal& who,
                                                               std::int64_t patient_id) const {
  if (Status s = require_patient_access(who, patient_id, "read the progress"); !s) {
    return make_error(s.error());
  }
  auto q = detail::run(
      db_,
      "SELECT s.id, s.started_at_ms, s.game, COUNT(t.id), AVG(t.success), AVG(t.gain_db), "
      "AVG(t.peak_speed_m_s), AVG(t.movement_time_s) FROM sessions s "
      "LEFT JOIN trials t ON t.session_id = s.id WHERE s.patient_id = ? "
      "GROUP BY s.id, s.started_at_ms, s.game ORDER BY s.started_at_ms, s.id",
      {QVariant(static_cast<qlonglong>(patient_id))}, "table trials: progress");
  if (!q)
    return make_error(q.error());
  std::vector<SessionProgress> out;
  while (q.value().next()) {
    const QSqlQuery& r = q.value();
    SessionProgress p;
    p.session_id = r.value(0).toLongLong();
    p.started_at_ms = r.value(1).toLongLong();
    p.game = detail::str(r.value(2).toString());
    p.trial_count = r.value(3).toLongLong();
    p.success_rate = r.value(4).isNull() ? 0.0 : r.value(4).toDouble();
    p.mean_gain_db = detail::opt_real(r.value(5));
    p.mean_peak_speed_m_s = detail::opt_real(r.value(6));
    p.mean_movement_time_s = detail::opt_real(r.value(7));
    out.push_back(p);
  }
  if (Status read = detail::rows_read(db_, q.value(), "table trials: progress"); !read)
    return make_error(read.error());
  return out;
}

}  // namespace egoreach::db
