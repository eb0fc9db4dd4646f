#include "egoreach/db/assessments.h"

#include <cmath>

#include "egoreach/db/audit_log.h"
#include "sql.h"

namespace egoreach::db {

Result<std::pair<double, double>> assessment_range(const std::string& instrument) {
  if (instrument == "fugl_meyer_ue")
    return std::make_pair(0.0, 66.0);
  if (instrument == "arat")
    return std::make_pair(0.0, 57.0);
  // Box and Block: blocks moved in one minute; 150 is far above any recorded norm.
  if (instrument == "box_and_block")
    return std::make_pair(0.0, 150.0);
  return make_error("clinical assessment: unknown instrument '" + instrument +
                    "' (expected fugl_meyer_ue, arat or box_and_block)");
}

Result<std::int64_t> AssessmentRepository::create(const Principal& who, const AssessmentData& d,
                                                  std::optional<std::int64_t> at_ms) {
  if (Status s = require_staff(who, "record a clinical assessment"); !s)
    return make_error(s.error());
  auto range = assessment_range(d.instrument);
  if (!range)
    return make_error(range.error());
  if (!std::isfinite(d.score) || d.score < range.value().first || d.score > range.value().second) {
    return make_error("clinical assessment '" + d.instrument + "': field score " +
                      std::to_string(d.score) + " is outside " +
                      std::to_string(range.value().first) + ".." +
                      std::to_string(range.value().second));
  }
  if (d.side != "left" && d.side != "right") {
    return make_error("clinical assessment '" + d.instrument + "': field side '" + d.side +
                      "' is not left or right");
  }
  const std::string where = "table clinical_assessments: create";
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO clinical_assessments (patient_id, instrument, side, score, items, "
      "assessed_at_ms, instrument_version) VALUES (?, ?, ?, ?, ?, ?, ?)",
      {QVariant(static_cast<qlonglong>(d.patient_id)), detail::qs(d.instrument), detail::qs(d.side),
       QVariant(d.score), detail::qs(d.items),
       QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms())),
       detail::opt(d.instrument_version.empty()
                       ? std::nullopt
                       : std::optional<std::string>(d.instrument_version))},
      where);
  if (!id)
    return make_error(id.error());
  AuditLog audit(db_);
  if (Status s = audit.append(who, "insert", "clinical_assessments", id.value(), d.patient_id,
                              d.instrument + " " + d.side + " " + std::to_string(d.score));
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Result<std::vector<Assessment>> AssessmentRepository::list_for_patient(
    const Principal& who, std::int64_t patient_id) const {
  if (Status s = require_staff(who, "read clinical assessments"); !s)
    return make_error(s.error());
  auto q = detail::run(
      db_,
      "SELECT id, instrument, side, score, items, assessed_at_ms, instrument_version FROM "
      "clinical_assessments WHERE patient_id = ? ORDER BY assessed_at_ms, id",
      {QVariant(static_cast<qlonglong>(patient_id))}, "table clinical_assessments: list");
  if (!q)
    return make_error(q.error());
  std::vector<Assessment> out;
  while (q.value().next()) {
    const QSqlQuery& r = q.value();
    Assessment a;
    a.id = r.value(0).toLongLong();
    a.data.patient_id = patient_id;
    a.data.instrument = detail::str(r.value(1).toString());
    a.data.side = detail::str(r.value(2).toString());
    a.data.score = r.value(3).toDouble();
    a.data.items = detail::str(r.value(4).toString());
    a.assessed_at_ms = r.value(5).toLongLong();
    a.data.instrument_version = detail::str(r.value(6).toString());
    out.push_back(std::move(a));
  }
  if (Status read = detail::rows_read(db_, q.value(), "table clinical_assessments: list"); !read)
    return make_error(read.error());
  return out;
}

}  // namespace egoreach::db
