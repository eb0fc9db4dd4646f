#include "egoreach/db/assessments.h"

#include <charconv>
#include <cmath>
#include <set>

#include "built_in_scoring.h"
#include "egoreach/db/audit_log.h"
#include "sql.h"

namespace egoreach::db {

namespace {

// The items `score_id` is computed from, through the scores it aggregates.
void items_of_score(const instruments::Instrument& in, const std::string& score_id,
                    std::set<std::string>& out) {
  for (const instruments::ScoreRule& rule : in.scores) {
    if (rule.id != score_id)
      continue;
    for (const std::string& op : rule.operands) {
      if (in.item(op) != nullptr)
        out.insert(op);
      else
        items_of_score(in, op, out);
    }
  }
}

}  // namespace

Result<instruments::Answers> parse_assessment_items(const std::string& items) {
  instruments::Answers out;
  std::size_t pos = 0;
  while (pos < items.size()) {
    const std::size_t end = std::min(items.find(';', pos), items.size());
    const std::string entry = items.substr(pos, end - pos);
    const std::size_t eq = entry.find('=');
    int value = 0;
    const char* first = entry.data() + (eq == std::string::npos ? 0 : eq + 1);
    const char* last = entry.data() + entry.size();
    const auto [stop, ec] = std::from_chars(first, last, value);
    if (eq == std::string::npos || eq == 0 || ec != std::errc() || stop != last || first == last ||
        out.count(entry.substr(0, eq))) {
      return make_error("clinical assessment: item scores: entry '" + entry +
                        "' is not one 'item=integer' of its own");
    }
    out[entry.substr(0, eq)] = value;
    pos = end + 1;
  }
  return out;
}

std::string assessment_score_id(const instruments::Instrument& in, const std::string& side) {
  for (const instruments::ScoreRule& rule : in.scores) {
    if (rule.id == side)
      return side;
  }
  return "total";
}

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
  if (d.side != "left" && d.side != "right") {
    return make_error("clinical assessment '" + d.instrument + "': field side '" + d.side +
                      "' is not left or right");
  }
  // The score stored must follow from the item scores by the built-in definition.
  auto definition =
      detail::built_in_definition("clinical assessment", d.instrument, d.instrument_version);
  if (!definition)
    return make_error(definition.error());
  const instruments::Instrument& in = *definition.value();
  const std::string label = "clinical assessment '" + in.id + "' " + in.version;
  if (in.kind != instruments::InstrumentKind::clinical_scale)
    return make_error(label + ": not a clinical scale");
  auto items = parse_assessment_items(d.items);
  if (!items)
    return make_error(label + ": " + items.error());
  const std::string score_id = assessment_score_id(in, d.side);
  std::set<std::string> needed;
  items_of_score(in, score_id, needed);
  for (const auto& [item, value] : items.value()) {
    if (in.item(item) != nullptr && !needed.count(item))
      return make_error(label + ": item '" + item + "' does not count in the " + d.side +
                        " side's score");
  }
  auto scored = instruments::score_available(in, items.value());
  if (!scored)
    return make_error("clinical assessment: " + scored.error());
  for (const instruments::Item& item : in.items) {
    if (needed.count(item.id) && !scored.value().answers.count(item.id)) {
      return make_error(label + ": item '" + item.id +
                        "': no answer (every item is required, unless a credit rule fills it)");
    }
  }
  if (Status s = detail::check_given_scores(label, {{score_id, d.score}}, scored.value()); !s)
    return make_error(s.error());
  auto range = assessment_range(d.instrument);
  if (!range)
    return make_error(range.error());
  if (d.score < range.value().first || d.score > range.value().second) {
    return make_error("clinical assessment '" + d.instrument + "': field score " +
                      std::to_string(d.score) + " is outside " +
                      std::to_string(range.value().first) + ".." +
                      std::to_string(range.value().second));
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
