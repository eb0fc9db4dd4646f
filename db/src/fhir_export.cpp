#include "egoreach/db/fhir_export.h"

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUuid>

#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/fhir_questionnaire.h"
#include "egoreach/db/instrument_definitions.h"
#include "egoreach/db/patient_record.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"
#include "sql.h"

namespace egoreach::db {

namespace {

using detail::qs;

// Deterministic ids: the same record exports to the same resource id every time.
QString uuid_for(const std::string& name) {
  static const QUuid ns =
      QUuid::fromString(QStringLiteral("{6f1d3c5e-2b7a-4f0e-9c1d-8a4b2e6f7d10}"));
  return QUuid::createUuidV5(ns, qs(name)).toString(QUuid::WithoutBraces);
}

QString when(std::int64_t ms) {
  return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString(Qt::ISODateWithMs);
}

QJsonObject local_code(const char* code, const char* display) {
  return QJsonObject{
      {"coding", QJsonArray{QJsonObject{
                     {"system", kEgoReachCodeSystem}, {"code", code}, {"display", display}}}},
      {"text", display}};
}

QJsonObject quantity(double value, const char* ucum, const char* unit) {
  return QJsonObject{{"value", value}, {"unit", unit}, {"system", kUcumSystem}, {"code", ucum}};
}

QJsonObject ref(const QString& uuid) {
  return QJsonObject{{"reference", "urn:uuid:" + uuid}};
}

class BundleBuilder {
 public:
  void add(const QString& uuid, QJsonObject resource) {
    resource.insert("id", uuid);
    entries_.append(QJsonObject{{"fullUrl", "urn:uuid:" + uuid}, {"resource", resource}});
  }
  QJsonObject bundle(const std::string& patient_key, std::int64_t now_ms) const {
    return QJsonObject{{"resourceType", "Bundle"},
                       {"id", uuid_for("bundle/" + patient_key + "/" + std::to_string(now_ms))},
                       {"type", "collection"},
                       {"timestamp", when(now_ms)},
                       {"entry", entries_}};
  }

 private:
  QJsonArray entries_;
};

QJsonObject observation(const QString& patient, const QJsonObject& code, const QString& effective) {
  return QJsonObject{
      {"resourceType", "Observation"},
      {"status", "final"},
      {"category",
       QJsonArray{QJsonObject{
           {"coding", QJsonArray{QJsonObject{
                          {"system", "http://terminology.hl7.org/CodeSystem/observation-category"},
                          {"code", "therapy"},
                          {"display", "Therapy"}}}}}}},
      {"code", code},
      {"subject", ref(patient)},
      {"effectiveDateTime", effective}};
}

// An answer as FHIR: integers (every instrument's answers) as valueInteger.
QJsonObject answer_value(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e9)
    return QJsonObject{{"valueInteger", static_cast<int>(value)}};
  return QJsonObject{{"valueDecimal", value}};
}

// "id=value;id=value" as stored by the clinical assessments.
std::map<std::string, double> parse_item_list(const std::string& items) {
  std::map<std::string, double> out;
  std::size_t pos = 0;
  while (pos < items.size()) {
    const std::size_t end = std::min(items.find(';', pos), items.size());
    const std::string entry = items.substr(pos, end - pos);
    const std::size_t eq = entry.find('=');
    if (eq != std::string::npos && eq > 0) {
      bool ok = false;
      const double v = QString::fromStdString(entry.substr(eq + 1)).toDouble(&ok);
      if (ok)
        out[entry.substr(0, eq)] = v;
    }
    pos = end + 1;
  }
  return out;
}

QJsonArray response_items(const std::map<std::string, double>& answers) {
  QJsonArray items;
  for (const auto& [item, value] : answers) {
    items.append(QJsonObject{{"linkId", qs(item)}, {"answer", QJsonArray{answer_value(value)}}});
  }
  return items;
}

const char* procedure_status(SessionStatus s) {
  switch (s) {
    case SessionStatus::kPlanned:
      return "preparation";
    case SessionStatus::kActive:
      return "in-progress";
    case SessionStatus::kCompleted:
      return "completed";
    case SessionStatus::kAborted:
    case SessionStatus::kInterrupted:
    case SessionStatus::kStopped:
      return "stopped";
    case SessionStatus::kCancelled:
      return "not-done";
  }
  return "unknown";
}

}  // namespace

Result<std::string> export_patient_fhir(const Database& db, const Principal& who,
                                        std::int64_t patient_id, bool identified) {
  auto loaded = load_patient_record(db, who, patient_id);
  if (!loaded)
    return make_error(loaded.error());
  const PatientRecord& record = loaded.value();
  auto progress = TrialRepository(db).progress(who, patient_id);
  if (!progress)
    return make_error(progress.error());

  // The instruments with the texts the clinic imported: each one used is a Questionnaire.
  auto built_in = instruments::load_default_catalogue();
  if (!built_in)
    return make_error(built_in.error());
  auto catalogue = InstrumentDefinitionRepository(db).apply(
      who.is_staff() ? who : Principal::local_operator(), std::move(built_in).value());
  if (!catalogue)
    return make_error(catalogue.error());

  const PatientData& p = record.patient.data;
  const std::string key = "patient/" + p.pseudonym;
  BundleBuilder bundle;
  const QString patient_uuid = uuid_for(key);
  QJsonObject pat{{"resourceType", "Patient"},
                  {"identifier", QJsonArray{QJsonObject{{"system", kEgoReachPseudonymSystem},
                                                        {"value", qs(p.pseudonym)}}}},
                  {"gender", qs(p.sex)}};
  if (p.birth_year)
    pat.insert("birthDate", QString::number(*p.birth_year));
  if (identified && p.full_name) {
    pat.insert("name", QJsonArray{QJsonObject{{"text", qs(*p.full_name)}}});
  }
  // An archived record is kept, and exported, but no longer in use.
  pat.insert("active", !record.patient.archived_at_ms.has_value());
  bundle.add(patient_uuid, pat);

  if (const auto body = measured_body(p)) {
    const QString at = when(record.patient.updated_at_ms);
    const QString method = p.body_source == "tape" ? QStringLiteral("measured with a tape")
                                                   : QStringLiteral("calibration recording");
    for (const auto& [code, display, value] :
         {std::tuple{"body-stature", "Standing height", body->stature_m},
          std::tuple{"body-shoulder-width", "Shoulder width (joint to joint)",
                     body->shoulder_width_m},
          std::tuple{"body-upper-arm", "Upper arm length (shoulder to elbow)", body->upper_arm_m},
          std::tuple{"body-forearm", "Forearm length (elbow to wrist)", body->forearm_m}}) {
      QJsonObject o = observation(patient_uuid, local_code(code, display), at);
      o.insert("valueQuantity", quantity(value, "m", "m"));
      o.insert("method", QJsonObject{{"text", method}});
      bundle.add(uuid_for(key + "/" + code), o);
    }
  }

  // Per-session means of the metrics only the trial list has.
  struct Sums {
    double sparc = 0, ldlj = 0;
    int n_sparc = 0, n_ldlj = 0;
  };
  std::map<std::int64_t, Sums> sums;
  for (const Trial& t : record.trials) {
    Sums& s = sums[t.record.session_id];
    if (t.record.sparc) {
      s.sparc += *t.record.sparc;
      ++s.n_sparc;
    }
    if (t.record.ldlj) {
      s.ldlj += *t.record.ldlj;
      ++s.n_ldlj;
    }
  }
  std::map<std::int64_t, SessionProgress> by_session;
  for (const SessionProgress& sp : progress.value())
    by_session[sp.session_id] = sp;

  for (const Session& s : record.sessions) {
    const std::string skey = key + "/session/" + std::to_string(s.id);
    const QString proc_uuid = uuid_for(skey);
    QJsonObject period{{"start", when(s.started_at_ms)}};
    if (s.ended_at_ms)
      period.insert("end", when(*s.ended_at_ms));
    QJsonObject proc{
        {"resourceType", "Procedure"},
        {"status", procedure_status(s.status)},
        {"code", local_code("vr-reaching-session", "VR reaching rehabilitation session")},
        {"subject", ref(patient_uuid)},
        {"performedPeriod", period},
        {"note", QJsonArray{QJsonObject{{"text", "game " + qs(s.game) + ", status " +
                                                     qs(session_status_name(s.status))}}}}};
    bundle.add(proc_uuid, proc);
    const auto it = by_session.find(s.id);
    if (it == by_session.end() || it->second.trial_count == 0)
      continue;
    const SessionProgress& sp = it->second;
    const QString effective = s.ended_at_ms ? when(*s.ended_at_ms) : when(s.started_at_ms);
    auto add_obs = [&](const char* code, const char* display, const QJsonObject& value) {
      QJsonObject o = observation(patient_uuid, local_code(code, display), effective);
      o.insert("partOf", QJsonArray{ref(proc_uuid)});
      o.insert("valueQuantity", value);
      bundle.add(uuid_for(skey + "/" + code), o);
    };
    {
      QJsonObject o =
          observation(patient_uuid, local_code("trial-count", "Trials in the session"), effective);
      o.insert("partOf", QJsonArray{ref(proc_uuid)});
      o.insert("valueInteger", static_cast<int>(sp.trial_count));
      bundle.add(uuid_for(skey + "/trial-count"), o);
    }
    add_obs("success-rate", "Reach success rate", quantity(100.0 * sp.success_rate, "%", "%"));
    if (sp.mean_gain_db) {
      add_obs("mean-gain", "Mean movement gain", quantity(*sp.mean_gain_db, "dB", "dB"));
    }
    if (sp.mean_peak_speed_m_s) {
      add_obs("mean-peak-speed", "Mean peak hand speed",
              quantity(*sp.mean_peak_speed_m_s, "m/s", "m/s"));
    }
    if (sp.mean_movement_time_s) {
      add_obs("mean-movement-time", "Mean movement time",
              quantity(*sp.mean_movement_time_s, "s", "s"));
    }
    const Sums& sm = sums[s.id];
    if (sm.n_sparc > 0) {
      add_obs("mean-sparc", "Mean spectral arc length (SPARC)",
              quantity(sm.sparc / sm.n_sparc, "1", "1"));
    }
    if (sm.n_ldlj > 0) {
      add_obs("mean-ldlj", "Mean log dimensionless jerk (LDLJ)",
              quantity(sm.ldlj / sm.n_ldlj, "1", "1"));
    }
  }

  for (const StaircaseRun& r : record.staircases) {
    QJsonObject o =
        observation(patient_uuid, local_code("jnd", "Detection threshold of movement distortion"),
                    when(r.created_at_ms));
    QJsonObject value = quantity(r.data.jnd_db, "dB", "dB");
    // A censored JND is a bound: the JND lies below ("<") or above (">") the value.
    if (r.data.jnd_censoring != calibration::Censoring::none)
      value.insert("comparator", r.data.jnd_censoring == calibration::Censoring::below ? "<" : ">");
    o.insert("valueQuantity", value);
    o.insert("method", QJsonObject{{"text", "staircase " + qs(r.data.method) + ", " +
                                                QString::number(r.data.steps.size()) + " trials"}});
    if (r.data.session_id) {
      o.insert("partOf",
               QJsonArray{ref(uuid_for(key + "/session/" + std::to_string(*r.data.session_id)))});
    }
    bundle.add(uuid_for(key + "/staircase/" + std::to_string(r.id)), o);
  }

  std::set<std::pair<std::string, std::string>> questionnaires;  // instrument, version
  const auto questionnaire_response =
      [&](const std::string& rkey, const std::string& instrument, const std::string& version,
          const std::map<std::string, double>& answers, std::int64_t at_ms) {
        const QString uuid = uuid_for(rkey);
        QJsonObject qr{{"resourceType", "QuestionnaireResponse"},
                       {"questionnaire", qs(questionnaire_canonical(instrument, version))},
                       {"status", "completed"},
                       {"subject", ref(patient_uuid)},
                       {"authored", when(at_ms)}};
        if (!answers.empty())
          qr.insert("item", response_items(answers));
        bundle.add(uuid, qr);
        questionnaires.insert({instrument, version});
        return uuid;
      };
  const auto title = [&](const std::string& instrument) {
    const instruments::Instrument* in = catalogue.value().find(instrument);
    return in != nullptr ? in->text("en", "title") : instrument;
  };

  for (const Assessment& a : record.assessments) {
    const bool bbt = a.data.instrument == "box_and_block";
    const std::string akey = key + "/assessment/" + std::to_string(a.id);
    const std::string code = a.data.instrument;
    QJsonObject o = observation(patient_uuid, QJsonObject{}, when(a.assessed_at_ms));
    o.insert("code", QJsonObject{{"coding", QJsonArray{QJsonObject{{"system", kEgoReachCodeSystem},
                                                                   {"code", qs(code)},
                                                                   {"display", qs(title(code))}}}},
                                 {"text", qs(title(code) + " total")}});
    o.insert("bodySite", QJsonObject{{"text", qs(a.data.side) + " upper limb"}});
    o.insert("valueQuantity", bbt ? quantity(a.data.score, "/min", "blocks/min")
                                  : quantity(a.data.score, "{score}", "score"));
    // The item scores the total was computed from, against the instrument's Questionnaire.
    if (const auto items = parse_item_list(a.data.items); !items.empty()) {
      o.insert("derivedFrom", QJsonArray{ref(questionnaire_response(
                                  akey + "/items", a.data.instrument, a.data.instrument_version,
                                  items, a.assessed_at_ms))});
    }
    bundle.add(uuid_for(akey), o);
  }

  for (const QuestionnaireResponse& q : record.questionnaires) {
    const std::string qkey = key + "/questionnaire/" + std::to_string(q.id);
    const QString qr_uuid = questionnaire_response(
        qkey, q.data.instrument, q.data.instrument_version, q.data.answers, q.answered_at_ms);
    for (const auto& [scale, score] : q.data.scores) {
      const std::string code = "score-" + q.data.instrument + "-" + scale;
      QJsonObject o = observation(patient_uuid, QJsonObject{}, when(q.answered_at_ms));
      o.insert("code",
               QJsonObject{{"coding", QJsonArray{QJsonObject{{"system", kEgoReachCodeSystem},
                                                             {"code", qs(code)}}}},
                           {"text", qs(title(q.data.instrument) + ": " + scale)}});
      o.insert("derivedFrom", QJsonArray{ref(qr_uuid)});
      o.insert("valueQuantity", quantity(score, "{score}", "score"));
      bundle.add(uuid_for(qkey + "/" + code), o);
    }
  }

  // The Questionnaire of every instrument and version answered (an unknown version, of a
  // row older than the definitions, keeps its canonical reference without a resource).
  for (const auto& [instrument, version] : questionnaires) {
    const instruments::Instrument* in = catalogue.value().find(instrument);
    if (in == nullptr || in->version != version)
      continue;
    bundle.add(uuid_for("questionnaire/" + instrument + "/" + version), fhir_questionnaire(*in));
  }

  const QJsonObject doc = bundle.bundle(key, detail::now_ms());
  return QJsonDocument(doc).toJson(QJsonDocument::Indented).toStdString();
}

}  // namespace egoreach::db
