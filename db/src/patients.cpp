#include "egoreach/db/patients.h"

#include <cmath>

#include "egoreach/db/audit_log.h"
#include "sql.h"

namespace egoreach::db {

namespace {

bool one_of(const std::string& v, std::initializer_list<const char*> allowed) {
  for (const char* a : allowed) {
    if (v == a)
      return true;
  }
  return false;
}

constexpr const char* kColumns =
    "id, pseudonym, full_name, birth_year, sex, handedness, affected_side, height_m, notes, "
    "body_source, body_calibration_file, shoulder_width_m, upper_arm_m, forearm_m, "
    "created_at_ms, updated_at_ms, archived_at_ms";

Patient read_patient(const QSqlQuery& r) {
  Patient p;
  p.id = r.value(0).toLongLong();
  p.data.pseudonym = detail::str(r.value(1).toString());
  p.data.full_name = detail::opt_text(r.value(2));
  if (!r.value(3).isNull())
    p.data.birth_year = r.value(3).toInt();
  p.data.sex = detail::str(r.value(4).toString());
  p.data.handedness = detail::str(r.value(5).toString());
  p.data.affected_side = detail::str(r.value(6).toString());
  p.data.height_m = detail::opt_real(r.value(7));
  p.data.notes = detail::str(r.value(8).toString());
  p.data.body_source = detail::str(r.value(9).toString());
  p.data.body_calibration_file = detail::opt_text(r.value(10));
  p.data.shoulder_width_m = detail::opt_real(r.value(11));
  p.data.upper_arm_m = detail::opt_real(r.value(12));
  p.data.forearm_m = detail::opt_real(r.value(13));
  p.created_at_ms = r.value(14).toLongLong();
  p.updated_at_ms = r.value(15).toLongLong();
  p.archived_at_ms = detail::opt_int(r.value(16));
  return p;
}

std::vector<QVariant> data_binds(const PatientData& d) {
  return {detail::qs(d.pseudonym),
          detail::opt(d.full_name),
          d.birth_year ? QVariant(static_cast<qlonglong>(*d.birth_year)) : detail::null_int(),
          detail::qs(d.sex),
          detail::qs(d.handedness),
          detail::qs(d.affected_side),
          detail::opt(d.height_m),
          detail::qs(d.notes),
          detail::qs(d.body_source),
          detail::opt(d.body_calibration_file),
          detail::opt(d.shoulder_width_m),
          detail::opt(d.upper_arm_m),
          detail::opt(d.forearm_m)};
}

std::string describe(const std::string& pseudonym, std::int64_t id) {
  return "patient '" + pseudonym + "' (id " + std::to_string(id) + ")";
}

}  // namespace

std::optional<simulation::BodyDimensions> measured_body(const PatientData& d) {
  if (d.body_source == "none" || !d.height_m || !d.shoulder_width_m || !d.upper_arm_m ||
      !d.forearm_m)
    return std::nullopt;
  return simulation::BodyDimensions{*d.height_m, *d.shoulder_width_m, *d.upper_arm_m, *d.forearm_m};
}

namespace {

Status validate_body(const PatientData& d, const std::string& who) {
  const bool any_length = d.shoulder_width_m || d.upper_arm_m || d.forearm_m;
  if (d.body_source == "none") {
    if (any_length || d.body_calibration_file) {
      return make_error(who +
                        "field body_source 'none' with body dimensions: say where they come "
                        "from (tape or calibration)");
    }
    return {};
  }
  if (d.body_source != "tape" && d.body_source != "calibration") {
    return make_error(who + "field body_source '" + d.body_source +
                      "' is not none, tape or calibration");
  }
  if (d.body_source == "calibration" &&
      (!d.body_calibration_file || d.body_calibration_file->empty())) {
    return make_error(who + "field body_calibration_file is empty for a calibration body");
  }
  if (d.body_source == "tape" && d.body_calibration_file) {
    return make_error(who + "field body_calibration_file is set for a body measured by tape");
  }
  for (const auto& [name, value] :
       {std::pair{"height_m", d.height_m}, std::pair{"shoulder_width_m", d.shoulder_width_m},
        std::pair{"upper_arm_m", d.upper_arm_m}, std::pair{"forearm_m", d.forearm_m}}) {
    if (!value)
      return make_error(who + "field " + name + " is missing from the body's dimensions");
  }
  if (Status s = simulation::check_body_dimensions(*measured_body(d)); !s)
    return make_error(who + s.error());
  return {};
}

}  // namespace

Status validate_patient(const PatientData& d) {
  if (d.pseudonym.empty() || d.pseudonym.size() > 64) {
    return make_error("patient: field pseudonym must have 1 to 64 characters");
  }
  const std::string who = "patient '" + d.pseudonym + "': ";
  if (d.birth_year && (*d.birth_year < 1900 || *d.birth_year > 2100)) {
    return make_error(who + "field birth_year " + std::to_string(*d.birth_year) +
                      " is outside 1900..2100");
  }
  if (!one_of(d.sex, {"female", "male", "other", "unknown"})) {
    return make_error(who + "field sex '" + d.sex + "' is not female, male, other or unknown");
  }
  if (!one_of(d.handedness, {"left", "right", "ambidextrous", "unknown"})) {
    return make_error(who + "field handedness '" + d.handedness +
                      "' is not left, right, ambidextrous or unknown");
  }
  if (!one_of(d.affected_side, {"left", "right", "both", "none"})) {
    return make_error(who + "field affected_side '" + d.affected_side +
                      "' is not left, right, both or none");
  }
  if (d.height_m && !(std::isfinite(*d.height_m) && *d.height_m > 0.5 && *d.height_m < 2.5)) {
    return make_error(who + "field height_m must be between 0.5 and 2.5 metres");
  }
  return validate_body(d, who);
}

Status require_active_patient(const Database& db, std::int64_t patient_id,
                              std::string_view action) {
  const std::string where = "table patients: " + std::string(action);
  auto version = db.schema_version();
  if (!version)
    return make_error(version.error());
  const bool archivable = version.value() >= kPatientRecordVersion;
  auto q = detail::run(db,
                       archivable ? "SELECT pseudonym, archived_at_ms FROM patients WHERE id = ?"
                                  : "SELECT pseudonym, NULL FROM patients WHERE id = ?",
                       {QVariant(static_cast<qlonglong>(patient_id))}, where);
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error(where + ": no patient " + std::to_string(patient_id));
  if (!q.value().value(1).isNull()) {
    return make_error(describe(detail::str(q.value().value(0).toString()), patient_id) +
                      " is archived: restore the patient to " + std::string(action));
  }
  return {};
}

Result<std::int64_t> PatientRepository::create(const Principal& who, const PatientData& data) {
  if (Status s = require_staff(who, "create a patient"); !s)
    return make_error(s.error());
  if (Status s = validate_patient(data); !s)
    return make_error(s.error());
  auto tx = detail::WriteTransaction::begin(db_, "table patients: create");
  if (!tx)
    return make_error(tx.error());
  auto dup = detail::run(db_, "SELECT 1 FROM patients WHERE pseudonym = ?",
                         {detail::qs(data.pseudonym)}, "table patients: create");
  if (!dup)
    return make_error(dup.error());
  if (dup.value().next()) {
    return make_error("table patients: pseudonym '" + data.pseudonym + "' is already used");
  }
  dup.value().finish();
  std::vector<QVariant> binds = data_binds(data);
  const qlonglong now = detail::now_ms();
  binds.emplace_back(now);
  binds.emplace_back(now);
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO patients (pseudonym, full_name, birth_year, sex, handedness, affected_side, "
      "height_m, notes, body_source, body_calibration_file, shoulder_width_m, upper_arm_m, "
      "forearm_m, created_at_ms, updated_at_ms) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
      binds, "table patients: create");
  if (!id)
    return make_error(id.error());
  AuditLog audit(db_);
  if (Status s = audit.append(who, "insert", "patients", id.value(), id.value(),
                              "pseudonym '" + data.pseudonym + "'");
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Status PatientRepository::update(const Principal& who, std::int64_t patient_id,
                                 const PatientData& data) {
  if (Status s = require_staff(who, "change a patient"); !s)
    return s;
  if (Status s = validate_patient(data); !s)
    return s;
  auto tx = detail::WriteTransaction::begin(db_, "table patients: update");
  if (!tx)
    return make_error(tx.error());
  std::vector<QVariant> binds = data_binds(data);
  binds.emplace_back(static_cast<qlonglong>(detail::now_ms()));
  binds.emplace_back(static_cast<qlonglong>(patient_id));
  auto q = detail::run(db_,
                       "UPDATE patients SET pseudonym = ?, full_name = ?, birth_year = ?, sex = ?, "
                       "handedness = ?, affected_side = ?, height_m = ?, notes = ?, "
                       "body_source = ?, body_calibration_file = ?, shoulder_width_m = ?, "
                       "upper_arm_m = ?, forearm_m = ?, updated_at_ms = ? WHERE id = ? "
                       "RETURNING id",
                       binds, "table patients: update");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error("table patients: no patient " + std::to_string(patient_id));
  q.value().finish();
  AuditLog audit(db_);
  if (Status s = audit.append(who, "update", "patients", patient_id, patient_id,
                              "pseudonym '" + data.pseudonym + "'");
      !s) {
    return s;
  }
  return tx.value().commit();
}

Result<Patient> PatientRepository::get(const Principal& who, std::int64_t patient_id) const {
  if (Status s = require_patient_access(who, patient_id, "read the record"); !s) {
    return make_error(s.error());
  }
  auto q = detail::run(db_, std::string("SELECT ") + kColumns + " FROM patients WHERE id = ?",
                       {QVariant(static_cast<qlonglong>(patient_id))}, "table patients: get");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error("table patients: no patient " + std::to_string(patient_id));
  return read_patient(q.value());
}

Result<std::vector<PatientSummary>> PatientRepository::list(const Principal& who,
                                                            PatientListScope scope) const {
  if (Status s = require_staff(who, "list patients"); !s)
    return make_error(s.error());
  const char* filter = scope == PatientListScope::kActive ? "WHERE p.archived_at_ms IS NULL "
                       : scope == PatientListScope::kArchived
                           ? "WHERE p.archived_at_ms IS NOT NULL "
                           : "";
  // Aggregating sessions first keeps this one pass over an index (SPEC section 9:
  // the list opens in under 200 ms with 10,000 patients).
  auto q = detail::run(db_,
                       std::string("SELECT p.id, p.pseudonym, p.affected_side, COALESCE(s.n, 0), "
                                   "s.last_ms, p.archived_at_ms FROM patients p LEFT JOIN "
                                   "(SELECT patient_id, COUNT(*) AS n, MAX(started_at_ms) AS "
                                   "last_ms FROM sessions GROUP BY patient_id) s ON s.patient_id "
                                   "= p.id ") +
                           filter + "ORDER BY p.pseudonym",
                       {}, "table patients: list");
  if (!q)
    return make_error(q.error());
  std::vector<PatientSummary> out;
  while (q.value().next()) {
    const QSqlQuery& r = q.value();
    PatientSummary s;
    s.id = r.value(0).toLongLong();
    s.pseudonym = detail::str(r.value(1).toString());
    s.affected_side = detail::str(r.value(2).toString());
    s.session_count = r.value(3).toLongLong();
    s.last_session_ms = detail::opt_int(r.value(4));
    s.archived = !r.value(5).isNull();
    out.push_back(std::move(s));
  }
  if (Status read = detail::rows_read(db_, q.value(), "table patients: list"); !read)
    return make_error(read.error());
  return out;
}

Status PatientRepository::set_archived(const Principal& who, std::int64_t patient_id,
                                       bool archived) {
  const char* action = archived ? "archive a patient" : "restore a patient";
  if (Status s = require_staff(who, action); !s)
    return s;
  const std::string where = std::string("table patients: ") + (archived ? "archive" : "restore");
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  auto current = detail::run(db_, "SELECT pseudonym, archived_at_ms FROM patients WHERE id = ?",
                             {QVariant(static_cast<qlonglong>(patient_id))}, where);
  if (!current)
    return make_error(current.error());
  if (!current.value().next())
    return make_error(where + ": no patient " + std::to_string(patient_id));
  const std::string name = describe(detail::str(current.value().value(0).toString()), patient_id);
  const bool was_archived = !current.value().value(1).isNull();
  current.value().finish();
  if (was_archived == archived)
    return make_error(name + (archived ? " is already archived" : " is not archived"));
  const qlonglong now = detail::now_ms();
  auto q =
      detail::run(db_, "UPDATE patients SET archived_at_ms = ?, updated_at_ms = ? WHERE id = ?",
                  {archived ? QVariant(now) : detail::null_int(), QVariant(now),
                   QVariant(static_cast<qlonglong>(patient_id))},
                  where);
  if (!q)
    return make_error(q.error());
  AuditLog audit(db_);
  if (Status s = audit.append(who, archived ? "archive" : "restore", "patients", patient_id,
                              patient_id, name);
      !s) {
    return s;
  }
  return tx.value().commit();
}

}  // namespace egoreach::db
