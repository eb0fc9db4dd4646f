#include "report/report_model.h"

#include <algorithm>
#include <map>

#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/instrument_definitions.h"
#include "egoreach/db/patient_record.h"
#include "egoreach/version.h"
#include "report/jnd_by_sign.h"

namespace egoreach::report {

namespace {

SignJnd sign_jnd(const ui::SignFit& s) {
  SignJnd out;
  out.answers = static_cast<int>(s.answers.size());
  if (s.fit) {
    out.jnd_db = s.fit->function.threshold_db;
    out.se_db = s.fit->threshold_se_db;
    out.censoring = s.fit->censoring;
  }
  return out;
}

QString number_text(double v) {
  return QString::number(v, 'g', 6);
}

// The instrument's title and facts from the catalogue; the id alone when unknown.
ReportInstrument describe(const instruments::Catalogue& catalogue, const std::string& id,
                          const std::string& version, const std::string& language) {
  ReportInstrument out;
  out.id = id;
  out.version = version;
  out.title = QString::fromStdString(id);
  if (const instruments::Instrument* in = catalogue.find(id)) {
    out.title = QString::fromStdString(in->text(language, "title"));
    out.unconfirmed = in->unconfirmed;
    out.clinical = in->kind == instruments::InstrumentKind::clinical_scale;
    if (out.version.empty())
      out.version = in->version;
  }
  return out;
}

}  // namespace

QDate local_date(std::int64_t ms) {
  return QDateTime::fromMSecsSinceEpoch(ms).date();
}

Result<ReportModel> gather_report(const db::Database& db, const db::Principal& who,
                                  const ReportRequest& request) {
  if (!request.from.isValid() || !request.to.isValid())
    return make_error("the report's period needs a valid start and end date");
  if (request.from > request.to) {
    return make_error("the report's period starts (" +
                      request.from.toString(Qt::ISODate).toStdString() + ") after it ends (" +
                      request.to.toString(Qt::ISODate).toStdString() + ")");
  }
  auto loaded = db::load_patient_record(db, who, request.patient_id);
  if (!loaded)
    return make_error(loaded.error());
  const db::PatientRecord& record = loaded.value();
  auto programs = db::ProgramRepository(db).list_for_patient(who, request.patient_id);
  if (!programs)
    return make_error(programs.error());
  auto built_in = instruments::load_default_catalogue();
  if (!built_in)
    return make_error(built_in.error());
  auto catalogue = db::InstrumentDefinitionRepository(db).apply(who, std::move(built_in).value());
  if (!catalogue)
    return make_error(catalogue.error());

  ReportModel model;
  model.request = request;
  model.generated_at = QDateTime::currentDateTime();
  model.product_version = QString::fromUtf8(kVersion);
  model.pseudonym = record.patient.data.pseudonym;
  if (request.identified)
    model.full_name = record.patient.data.full_name;
  model.birth_year = record.patient.data.birth_year;
  model.affected_side = record.patient.data.affected_side;
  const auto in_period = [&](std::int64_t ms) {
    const QDate d = local_date(ms);
    return d >= request.from && d <= request.to;
  };
  const auto before_end = [&](std::int64_t ms) { return local_date(ms) <= request.to; };

  // The programs in force: each one created by the period's end and not replaced by a
  // later one before the period starts.
  std::vector<db::Program> all = programs.value();
  std::sort(all.begin(), all.end(), [](const db::Program& a, const db::Program& b) {
    return a.created_at_ms < b.created_at_ms;
  });
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool replaced_before =
        i + 1 < all.size() && local_date(all[i + 1].created_at_ms) < request.from;
    if (before_end(all[i].created_at_ms) && !replaced_before)
      model.programs.push_back(all[i]);
  }

  std::map<std::int64_t, std::size_t> session_index;
  for (const db::Session& s : record.sessions) {
    if (!in_period(s.started_at_ms))
      continue;
    session_index[s.id] = model.sessions.size();
    ReportSession r;
    r.session = s;
    r.gain_db = s.gain_db;
    model.sessions.push_back(std::move(r));
  }
  std::sort(model.sessions.begin(), model.sessions.end(),
            [](const ReportSession& a, const ReportSession& b) {
              return a.session.started_at_ms < b.session.started_at_ms;
            });
  session_index.clear();
  for (std::size_t i = 0; i < model.sessions.size(); ++i)
    session_index[model.sessions[i].session.id] = i;
  // Means over the trials that have each value (a metric is missing on a failed reach).
  struct Sums {
    double gain = 0.0, time = 0.0, sparc = 0.0;
    int times = 0, sparcs = 0;
  };
  std::vector<Sums> sums(model.sessions.size());
  for (const db::Trial& t : record.trials) {
    const auto it = session_index.find(t.record.session_id);
    if (it == session_index.end())
      continue;
    ReportSession& r = model.sessions[it->second];
    ++r.trials;
    r.successes += t.record.success ? 1 : 0;
    Sums& sum = sums[it->second];
    sum.gain += t.record.gain_db;
    if (t.record.movement_time_s) {
      sum.time += *t.record.movement_time_s;
      ++sum.times;
    }
    if (t.record.sparc) {
      sum.sparc += *t.record.sparc;
      ++sum.sparcs;
    }
  }
  for (std::size_t i = 0; i < model.sessions.size(); ++i) {
    ReportSession& r = model.sessions[i];
    if (r.trials == 0)
      continue;
    if (!r.gain_db)
      r.gain_db = sums[i].gain / r.trials;
    if (sums[i].times > 0)
      r.movement_time_s = sums[i].time / sums[i].times;
    if (sums[i].sparcs > 0)
      r.sparc = sums[i].sparc / sums[i].sparcs;
  }

  for (const db::StaircaseRun& run : record.staircases) {
    if (!in_period(run.created_at_ms))
      continue;
    ReportJnd j;
    j.at_ms = run.created_at_ms;
    j.method = run.data.method;
    j.stored_jnd_db = run.data.jnd_db;
    j.stored_se_db = run.data.se_db;
    j.stored_censoring = run.data.jnd_censoring;
    const auto [amplify, hinder] = ui::fit_by_sign(run.data);
    j.amplify = sign_jnd(amplify);
    j.hinder = sign_jnd(hinder);
    model.jnds.push_back(std::move(j));
  }
  std::sort(model.jnds.begin(), model.jnds.end(),
            [](const ReportJnd& a, const ReportJnd& b) { return a.at_ms < b.at_ms; });

  // Scores by instrument (and side, for a clinical scale), each with its history.
  const std::string language = request.language.toStdString();
  std::map<std::pair<std::string, std::string>, ReportInstrument> by_key;
  for (const db::QuestionnaireResponse& q : record.questionnaires) {
    if (!in_period(q.answered_at_ms))
      continue;
    auto [it, added] = by_key.try_emplace({q.data.instrument, std::string()});
    if (added) {
      it->second =
          describe(catalogue.value(), q.data.instrument, q.data.instrument_version, language);
    }
    ReportScore score{q.answered_at_ms, {q.data.scores.begin(), q.data.scores.end()}};
    it->second.history.push_back(std::move(score));
  }
  for (const db::Assessment& a : record.assessments) {
    if (!in_period(a.assessed_at_ms))
      continue;
    auto [it, added] = by_key.try_emplace({a.data.instrument, a.data.side});
    if (added) {
      it->second =
          describe(catalogue.value(), a.data.instrument, a.data.instrument_version, language);
      it->second.clinical = true;
      it->second.side = QString::fromStdString(a.data.side);
      if (auto range = db::assessment_range(a.data.instrument)) {
        it->second.range = number_text(range.value().first) + QStringLiteral("..") +
                           number_text(range.value().second);
      }
    }
    it->second.history.push_back({a.assessed_at_ms, {{"score", a.data.score}}});
  }
  for (auto& [key, instrument] : by_key) {
    std::sort(instrument.history.begin(), instrument.history.end(),
              [](const ReportScore& a, const ReportScore& b) { return a.at_ms < b.at_ms; });
    model.instruments.push_back(std::move(instrument));
  }
  // Questionnaires first, then the clinical scales.
  std::stable_sort(model.instruments.begin(), model.instruments.end(),
                   [](const ReportInstrument& a, const ReportInstrument& b) {
                     return !a.clinical && b.clinical;
                   });
  return model;
}

Result<QDate> default_period_start(const db::Database& db, const db::Principal& who,
                                   std::int64_t patient_id, QDate today) {
  auto active = db::ProgramRepository(db).active_for_patient(who, patient_id);
  if (!active)
    return make_error(active.error());
  auto sessions = db::SessionRepository(db).list_for_patient(who, patient_id);
  if (!sessions)
    return make_error(sessions.error());
  QDate start = today;
  if (active.value())
    start = std::min(start, local_date(active.value()->created_at_ms));
  for (const db::Session& s : sessions.value())
    start = std::min(start, local_date(s.started_at_ms));
  return start;
}

}  // namespace egoreach::report
