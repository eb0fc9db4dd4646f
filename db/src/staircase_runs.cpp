#include "egoreach/db/staircase_runs.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <QByteArray>

#include "egoreach/db/audit_log.h"
#include "sql.h"

namespace egoreach::db {

namespace {

// Steps as text "level:y|n" separated by spaces (C locale, full precision).
std::string encode_steps(const std::vector<StaircaseStep>& steps) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(17);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (i > 0)
      out << ' ';
    out << steps[i].level_db << ':' << (steps[i].answered_yes ? 'y' : 'n');
  }
  return out.str();
}

std::vector<StaircaseStep> decode_steps(const std::string& text) {
  std::vector<StaircaseStep> steps;
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  std::string item;
  while (in >> item) {
    const std::size_t colon = item.rfind(':');
    if (colon == std::string::npos)
      continue;
    StaircaseStep s;
    s.level_db = std::strtod(item.substr(0, colon).c_str(), nullptr);
    s.answered_yes = item.substr(colon + 1) == "y";
    steps.push_back(s);
  }
  return steps;
}

// "below " / "above " before a bound in the audit text.
std::string censored_prefix(calibration::Censoring c) {
  return c == calibration::Censoring::none ? std::string() : std::string(to_string(c)) + " ";
}

}  // namespace

Result<std::int64_t> StaircaseRunRepository::create(const Principal& who, const StaircaseRunData& d,
                                                    std::optional<std::int64_t> at_ms) {
  if (Status s = require_patient_access(who, d.patient_id, "record a staircase run"); !s) {
    return make_error(s.error());
  }
  if (d.method != "updown" && d.method != "psi") {
    return make_error("staircase run: field method '" + d.method + "' is not updown or psi");
  }
  if (!std::isfinite(d.jnd_db))
    return make_error("staircase run: field jnd_db is not finite");
  for (const StaircaseStep& s : d.steps) {
    if (!std::isfinite(s.level_db))
      return make_error("staircase run: a level is not finite");
  }
  auto tx = detail::WriteTransaction::begin(db_, "table staircase_runs: create");
  if (!tx)
    return make_error(tx.error());
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO staircase_runs (patient_id, session_id, method, jnd_db, se_db, trial_count, "
      "levels, created_at_ms, jnd_censored) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
      {QVariant(static_cast<qlonglong>(d.patient_id)), detail::opt(d.session_id),
       detail::qs(d.method), QVariant(d.jnd_db), detail::opt(d.se_db),
       QVariant(static_cast<int>(d.steps.size())), detail::qs(encode_steps(d.steps)),
       QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms())),
       detail::censoring(d.jnd_censoring)},
      "table staircase_runs: create");
  if (!id)
    return make_error(id.error());
  AuditLog audit(db_);
  if (Status s = audit.append(
          who, "insert", "staircase_runs", id.value(), d.patient_id,
          "jnd " + censored_prefix(d.jnd_censoring) + std::to_string(d.jnd_db) + " dB");
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Result<std::vector<StaircaseRun>> StaircaseRunRepository::list_for_patient(
    const Principal& who, std::int64_t patient_id) const {
  if (Status s = require_patient_access(who, patient_id, "read the staircase runs"); !s) {
    return make_error(s.error());
  }
  auto q =
      detail::run(db_,
                  "SELECT id, patient_id, session_id, method, jnd_db, se_db, levels, "
                  "created_at_ms, jnd_censored FROM staircase_runs WHERE patient_id = ? "
                  "ORDER BY created_at_ms, id",
                  {QVariant(static_cast<qlonglong>(patient_id))}, "table staircase_runs: list");
  if (!q)
    return make_error(q.error());
  std::vector<StaircaseRun> out;
  while (q.value().next()) {
    const QSqlQuery& r = q.value();
    StaircaseRun run;
    run.id = r.value(0).toLongLong();
    run.data.patient_id = r.value(1).toLongLong();
    run.data.session_id = detail::opt_int(r.value(2));
    run.data.method = detail::str(r.value(3).toString());
    run.data.jnd_db = r.value(4).toDouble();
    run.data.se_db = detail::opt_real(r.value(5));
    run.data.steps = decode_steps(detail::str(r.value(6).toString()));
    run.created_at_ms = r.value(7).toLongLong();
    run.data.jnd_censoring = detail::read_censoring(r.value(8));
    out.push_back(std::move(run));
  }
  if (Status read = detail::rows_read(db_, q.value(), "table staircase_runs: list"); !read)
    return make_error(read.error());
  return out;
}

}  // namespace egoreach::db
