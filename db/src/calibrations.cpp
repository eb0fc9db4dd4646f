#include "egoreach/db/calibrations.h"

#include <cmath>

#include "egoreach/db/audit_log.h"
#include "sql.h"

namespace egoreach::db {

namespace {

constexpr const char* kColumns =
    "id, patient_id, created_at_ms, shoulder_width_m, left_arm_length_m, right_arm_length_m, "
    "eye_height_m, jnd_db, body_model, jnd_censored";

Calibration read_calibration(const QSqlQuery& r) {
  Calibration c;
  c.id = r.value(0).toLongLong();
  c.data.patient_id = r.value(1).toLongLong();
  c.created_at_ms = r.value(2).toLongLong();
  c.data.shoulder_width_m = r.value(3).toDouble();
  c.data.left_arm_length_m = r.value(4).toDouble();
  c.data.right_arm_length_m = r.value(5).toDouble();
  c.data.eye_height_m = r.value(6).toDouble();
  c.data.jnd_db = detail::opt_real(r.value(7));
  c.data.body_model = detail::str(r.value(8).toString());
  c.data.jnd_censoring = detail::read_censoring(r.value(9));
  return c;
}

Status check_range(const char* field, double v, double lo, double hi) {
  if (std::isfinite(v) && v > lo && v < hi)
    return {};
  return make_error(std::string("calibration: field ") + field + " = " + std::to_string(v) +
                    " is outside (" + std::to_string(lo) + ", " + std::to_string(hi) + ") metres");
}

}  // namespace

Result<std::int64_t> CalibrationRepository::create(const Principal& who, const CalibrationData& d,
                                                   std::optional<std::int64_t> at_ms) {
  if (Status s = require_staff(who, "calibrate a patient"); !s)
    return make_error(s.error());
  for (Status s : {check_range("shoulder_width_m", d.shoulder_width_m, 0.0, 1.0),
                   check_range("left_arm_length_m", d.left_arm_length_m, 0.0, 1.5),
                   check_range("right_arm_length_m", d.right_arm_length_m, 0.0, 1.5),
                   check_range("eye_height_m", d.eye_height_m, 0.0, 2.5)}) {
    if (!s)
      return make_error(s.error());
  }
  if (d.jnd_db && !std::isfinite(*d.jnd_db))
    return make_error("calibration: field jnd_db is not finite");
  if (!d.jnd_db && d.jnd_censoring != calibration::Censoring::none)
    return make_error("calibration: field jnd_censored is set without a jnd_db");
  auto tx = detail::WriteTransaction::begin(db_, "table calibrations: create");
  if (!tx)
    return make_error(tx.error());
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO calibrations (patient_id, created_at_ms, shoulder_width_m, left_arm_length_m, "
      "right_arm_length_m, eye_height_m, jnd_db, body_model, jnd_censored) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
      {QVariant(static_cast<qlonglong>(d.patient_id)),
       QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms())),
       QVariant(d.shoulder_width_m), QVariant(d.left_arm_length_m), QVariant(d.right_arm_length_m),
       QVariant(d.eye_height_m), detail::opt(d.jnd_db), detail::qs(d.body_model),
       detail::censoring(d.jnd_censoring)},
      "table calibrations: create");
  if (!id)
    return make_error(id.error());
  AuditLog audit(db_);
  if (Status s = audit.append(who, "insert", "calibrations", id.value(), d.patient_id, ""); !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Result<std::optional<Calibration>> CalibrationRepository::latest(const Principal& who,
                                                                 std::int64_t patient_id) const {
  auto all = list_for_patient(who, patient_id);
  if (!all)
    return make_error(all.error());
  if (all.value().empty())
    return std::optional<Calibration>();
  return std::optional<Calibration>(all.value().back());
}

Result<std::vector<Calibration>> CalibrationRepository::list_for_patient(
    const Principal& who, std::int64_t patient_id) const {
  if (Status s = require_patient_access(who, patient_id, "read the calibrations"); !s) {
    return make_error(s.error());
  }
  auto q = detail::run(db_,
                       std::string("SELECT ") + kColumns +
                           " FROM calibrations WHERE patient_id = ? ORDER BY created_at_ms, id",
                       {QVariant(static_cast<qlonglong>(patient_id))}, "table calibrations: list");
  if (!q)
    return make_error(q.error());
  std::vector<Calibration> out;
  while (q.value().next())
    out.push_back(read_calibration(q.value()));
  if (Status read = detail::rows_read(db_, q.value(), "table calibrations: list"); !read)
    return make_error(read.error());
  return out;
}

}  // namespace egoreach::db
