#include "egoreach/db/programs.h"

#include <cmath>

#include "egoreach/core/distortion/distortion.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/patients.h"
#include "sql.h"

namespace egoreach::db {

namespace {

constexpr const char* kColumns =
    "id, patient_id, name, games, sessions_per_week, trials_per_session, gain_policy, gain_db, "
    "min_gain_db, max_gain_db, active, created_at_ms, distortion, strength, action_range_m";

std::string join_games(const std::vector<std::string>& games) {
  std::string out;
  for (const std::string& g : games) {
    if (!out.empty())
      out += ',';
    out += g;
  }
  return out;
}

std::vector<std::string> split_games(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    if (end > start)
      out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

Program read_program(const QSqlQuery& r) {
  Program p;
  p.id = r.value(0).toLongLong();
  p.data.patient_id = r.value(1).toLongLong();
  p.data.name = detail::str(r.value(2).toString());
  p.data.games = split_games(detail::str(r.value(3).toString()));
  p.data.sessions_per_week = r.value(4).toInt();
  p.data.trials_per_session = r.value(5).toInt();
  p.data.gain_policy = detail::str(r.value(6).toString());
  p.data.gain_db = r.value(7).toDouble();
  p.data.min_gain_db = r.value(8).toDouble();
  p.data.max_gain_db = r.value(9).toDouble();
  p.data.active = r.value(10).toLongLong() != 0;
  p.created_at_ms = r.value(11).toLongLong();
  p.data.distortion = detail::str(r.value(12).toString());
  p.data.strength = r.value(13).toDouble();
  p.data.action_range_m = r.value(14).toDouble();
  return p;
}

Status validate_distortion(const ProgramData& d, const std::string& where) {
  if (d.distortion == "uniform") {
    if (d.strength != 0.0 || d.action_range_m != 0.0)
      return make_error(where + "fields strength and action_range_m must be 0 for a uniform gain");
    return {};
  }
  if (d.distortion != "exponential" && d.distortion != "cosine") {
    return make_error(where + "field distortion '" + d.distortion +
                      "' is not uniform, exponential or cosine");
  }
  const double max_strength =
      d.distortion == "cosine" ? kMaxAbsCosineStrengthM : kMaxAbsExponentialStrength;
  if (!std::isfinite(d.strength) || std::abs(d.strength) > max_strength) {
    const std::string bound = d.distortion == "cosine" ? "1 m" : "10";
    return make_error(where + "field strength must lie within -" + bound + ".." + bound +
                      " for the " + d.distortion + " distortion");
  }
  if (!std::isfinite(d.action_range_m) || d.action_range_m < kMinActionRangeM ||
      d.action_range_m > kMaxActionRangeM) {
    return make_error(where + "field action_range_m must lie within 0.01..2 m");
  }
  if (d.gain_policy != "fixed") {
    return make_error(where + "field gain_policy '" + d.gain_policy +
                      "' adapts a uniform gain: the " + d.distortion +
                      " distortion takes the fixed policy");
  }
  if (d.gain_db != 0.0) {
    return make_error(where + "field gain_db must be 0 with the " + d.distortion +
                      " distortion (it has no uniform gain)");
  }
  return {};
}

}  // namespace

Status validate_program(const ProgramData& d) {
  const std::string where = "program '" + d.name + "': ";
  if (d.name.empty())
    return make_error("program: field name is empty");
  if (d.games.empty())
    return make_error(where + "field games needs at least one game");
  for (const std::string& g : d.games) {
    if (g.empty() || g.find(',') != std::string::npos) {
      return make_error(where + "field games: game name '" + g + "' is empty or has a comma");
    }
  }
  if (d.sessions_per_week < 1 || d.sessions_per_week > 21) {
    return make_error(where + "field sessions_per_week must be 1..21");
  }
  if (d.trials_per_session < 1 || d.trials_per_session > 1000) {
    return make_error(where + "field trials_per_session must be 1..1000");
  }
  if (d.gain_policy != "fixed" && d.gain_policy != "below_jnd" && d.gain_policy != "progressive") {
    return make_error(where + "field gain_policy '" + d.gain_policy +
                      "' is not fixed, below_jnd or progressive");
  }
  if (!std::isfinite(d.gain_db) || !std::isfinite(d.min_gain_db) || !std::isfinite(d.max_gain_db) ||
      d.min_gain_db > d.gain_db || d.gain_db > d.max_gain_db) {
    return make_error(where + "gain_db must lie within the safety limits min_gain_db..max_gain_db");
  }
  return validate_distortion(d, where);
}

Result<std::int64_t> ProgramRepository::create(const Principal& who, const ProgramData& data) {
  if (Status s = require_staff(who, "create a prescription"); !s)
    return make_error(s.error());
  if (Status s = validate_program(data); !s)
    return make_error(s.error());
  auto tx = detail::WriteTransaction::begin(db_, "table programs: create");
  if (!tx)
    return make_error(tx.error());
  if (Status s = require_active_patient(db_, data.patient_id, "prescribe a program"); !s)
    return make_error(s.error());
  if (data.active) {
    auto off =
        detail::run(db_, "UPDATE programs SET active = 0 WHERE patient_id = ? AND active = 1",
                    {QVariant(static_cast<qlonglong>(data.patient_id))}, "table programs: create");
    if (!off)
      return make_error(off.error());
  }
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO programs (patient_id, name, games, sessions_per_week, trials_per_session, "
      "gain_policy, gain_db, min_gain_db, max_gain_db, active, created_at_ms, distortion, "
      "strength, action_range_m) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
      {QVariant(static_cast<qlonglong>(data.patient_id)), detail::qs(data.name),
       detail::qs(join_games(data.games)), QVariant(data.sessions_per_week),
       QVariant(data.trials_per_session), detail::qs(data.gain_policy), QVariant(data.gain_db),
       QVariant(data.min_gain_db), QVariant(data.max_gain_db), QVariant(data.active ? 1 : 0),
       QVariant(static_cast<qlonglong>(detail::now_ms())), detail::qs(data.distortion),
       QVariant(data.strength), QVariant(data.action_range_m)},
      "table programs: create");
  if (!id)
    return make_error(id.error());
  AuditLog audit(db_);
  if (Status s = audit.append(who, "insert", "programs", id.value(), data.patient_id,
                              "program '" + data.name + "' gain " + std::to_string(data.gain_db) +
                                  " dB in [" + std::to_string(data.min_gain_db) + ", " +
                                  std::to_string(data.max_gain_db) + "], " + data.distortion +
                                  " distortion");
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Status ProgramRepository::set_active(const Principal& who, std::int64_t program_id, bool active) {
  if (Status s = require_staff(who, "change a prescription"); !s)
    return s;
  auto tx = detail::WriteTransaction::begin(db_, "table programs: set active");
  if (!tx)
    return make_error(tx.error());
  auto q = detail::run(db_, "UPDATE programs SET active = ? WHERE id = ? RETURNING patient_id",
                       {QVariant(active ? 1 : 0), QVariant(static_cast<qlonglong>(program_id))},
                       "table programs: set active");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error("table programs: no program " + std::to_string(program_id));
  const std::int64_t patient = q.value().value(0).toLongLong();
  q.value().finish();
  if (active) {
    if (Status s = require_active_patient(db_, patient, "activate a program"); !s)
      return s;
  }
  AuditLog audit(db_);
  if (Status s = audit.append(who, "update", "programs", program_id, patient,
                              active ? "activated" : "deactivated");
      !s) {
    return s;
  }
  return tx.value().commit();
}

Result<Program> ProgramRepository::get(const Principal& who, std::int64_t program_id) const {
  auto q = detail::run(db_, std::string("SELECT ") + kColumns + " FROM programs WHERE id = ?",
                       {QVariant(static_cast<qlonglong>(program_id))}, "table programs: get");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error("table programs: no program " + std::to_string(program_id));
  Program p = read_program(q.value());
  if (Status s = require_patient_access(who, p.data.patient_id, "read the prescription"); !s) {
    return make_error(s.error());
  }
  return p;
}

Result<std::optional<Program>> ProgramRepository::active_for_patient(
    const Principal& who, std::int64_t patient_id) const {
  if (Status s = require_patient_access(who, patient_id, "read the prescription"); !s) {
    return make_error(s.error());
  }
  auto q = detail::run(db_,
                       std::string("SELECT ") + kColumns +
                           " FROM programs WHERE patient_id = ? AND active = 1 ORDER BY id DESC",
                       {QVariant(static_cast<qlonglong>(patient_id))}, "table programs: active");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return std::optional<Program>();
  return std::optional<Program>(read_program(q.value()));
}

Result<std::vector<Program>> ProgramRepository::list_for_patient(const Principal& who,
                                                                 std::int64_t patient_id) const {
  if (Status s = require_staff(who, "list prescriptions"); !s)
    return make_error(s.error());
  auto q = detail::run(
      db_, std::string("SELECT ") + kColumns + " FROM programs WHERE patient_id = ? ORDER BY id",
      {QVariant(static_cast<qlonglong>(patient_id))}, "table programs: list");
  if (!q)
    return make_error(q.error());
  std::vector<Program> out;
  while (q.value().next())
    out.push_back(read_program(q.value()));
  if (Status read = detail::rows_read(db_, q.value(), "table programs: list"); !read)
    return make_error(read.error());
  return out;
}

}  // namespace egoreach::db
