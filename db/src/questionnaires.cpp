#include "egoreach/db/questionnaires.h"

#include "built_in_scoring.h"
#include "egoreach/db/audit_log.h"
#include "sql.h"

namespace egoreach::db {

Result<std::int64_t> QuestionnaireRepository::create(const Principal& who,
                                                     const QuestionnaireResponseData& d,
                                                     std::optional<std::int64_t> at_ms) {
  if (Status s = require_patient_access(who, d.patient_id, "record a questionnaire"); !s) {
    return make_error(s.error());
  }
  // The scores stored are the scorer's, from the built-in definition: a caller's own scores
  // are checked against them, never stored as given.
  auto definition =
      detail::built_in_definition("questionnaire", d.instrument, d.instrument_version);
  if (!definition)
    return make_error(definition.error());
  auto scored = instruments::score_answers(*definition.value(), d.answers);
  if (!scored)
    return make_error("questionnaire: " + scored.error());
  if (Status s = detail::check_given_scores(
          "questionnaire '" + d.instrument + "' " + d.instrument_version, d.scores, scored.value());
      !s) {
    return make_error(s.error());
  }
  const std::string where = "table questionnaire_responses: create";
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO questionnaire_responses (patient_id, session_id, instrument, "
      "instrument_version, answered_at_ms) VALUES (?, ?, ?, ?, ?)",
      {QVariant(static_cast<qlonglong>(d.patient_id)), detail::opt(d.session_id),
       detail::qs(d.instrument), detail::qs(d.instrument_version),
       QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms()))},
      where);
  if (!id)
    return make_error(id.error());
  const QVariant rid(static_cast<qlonglong>(id.value()));
  for (const auto& [item, value] : d.answers) {
    auto q = detail::run(
        db_, "INSERT INTO questionnaire_answers (response_id, item, value) VALUES (?, ?, ?)",
        {rid, detail::qs(item), QVariant(value)}, "table questionnaire_answers: create");
    if (!q)
      return make_error(q.error());
  }
  for (const instruments::NamedScore& score : scored.value().scores) {
    auto q = detail::run(
        db_, "INSERT INTO questionnaire_scores (response_id, scale, score) VALUES (?, ?, ?)",
        {rid, detail::qs(score.id), QVariant(score.value)}, "table questionnaire_scores: create");
    if (!q)
      return make_error(q.error());
  }
  AuditLog audit(db_);
  if (Status s = audit.append(who, "insert", "questionnaire_responses", id.value(), d.patient_id,
                              "instrument '" + d.instrument + "'");
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Result<std::vector<QuestionnaireResponse>> QuestionnaireRepository::list_for_patient(
    const Principal& who, std::int64_t patient_id) const {
  if (Status s = require_patient_access(who, patient_id, "read the questionnaires"); !s) {
    return make_error(s.error());
  }
  auto q = detail::run(
      db_,
      "SELECT id, session_id, instrument, instrument_version, answered_at_ms "
      "FROM questionnaire_responses WHERE patient_id = ? ORDER BY answered_at_ms, id",
      {QVariant(static_cast<qlonglong>(patient_id))}, "table questionnaire_responses: list");
  if (!q)
    return make_error(q.error());
  std::vector<QuestionnaireResponse> out;
  while (q.value().next()) {
    const QSqlQuery& r = q.value();
    QuestionnaireResponse resp;
    resp.id = r.value(0).toLongLong();
    resp.data.patient_id = patient_id;
    resp.data.session_id = detail::opt_int(r.value(1));
    resp.data.instrument = detail::str(r.value(2).toString());
    resp.data.instrument_version = detail::str(r.value(3).toString());
    resp.answered_at_ms = r.value(4).toLongLong();
    out.push_back(std::move(resp));
  }
  if (Status read = detail::rows_read(db_, q.value(), "table questionnaire_responses: list"); !read)
    return make_error(read.error());
  q.value().finish();
  for (QuestionnaireResponse& resp : out) {
    const QVariant rid(static_cast<qlonglong>(resp.id));
    auto a = detail::run(db_, "SELECT item, value FROM questionnaire_answers WHERE response_id = ?",
                         {rid}, "table questionnaire_answers: list");
    if (!a)
      return make_error(a.error());
    while (a.value().next()) {
      resp.data.answers[detail::str(a.value().value(0).toString())] = a.value().value(1).toDouble();
    }
    if (Status read = detail::rows_read(db_, a.value(), "table questionnaire_answers: list"); !read)
      return make_error(read.error());
    auto s = detail::run(db_, "SELECT scale, score FROM questionnaire_scores WHERE response_id = ?",
                         {rid}, "table questionnaire_scores: list");
    if (!s)
      return make_error(s.error());
    while (s.value().next()) {
      resp.data.scores[detail::str(s.value().value(0).toString())] = s.value().value(1).toDouble();
    }
    if (Status read = detail::rows_read(db_, s.value(), "table questionnaire_scores: list"); !read)
      return make_error(read.error());
  }
  return out;
}

}  // namespace egoreach::db
