#include "egoreach/db/fhir_export.h"

#include <map>
#include <tuple>

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUuid>

#include "egoreach/db/assessments.h"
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

const char* procedure_status(SessionStatus s) {
  switch (s) {
    case SessionStatus::kActive:
      return "in-progress";
    case SessionStatus::kCompleted:
      return "completed";
    case SessionStatus::kAborted:
    case SessionStatus::kInterrupted:
      return "stopped";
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

  for (const Assessment& a : record.assessments) {
    const bool bbt = a.data.instrument == "box_and_block";
    const std::string code = a.data.instrument;
    QJsonObject o =
        observation(patient_uuid, local_code(code.c_str(), code.c_str()), when(a.assessed_at_ms));
    o.insert("code", QJsonObject{{"coding", QJsonArray{QJsonObject{{"system", kEgoReachCodeSystem},
                                                                   {"code", qs(code)}}}},
                                 {"text", qs(code)}});
    o.insert("bodySite", QJsonObject{{"text", qs(a.data.side) + " upper limb"}});
    o.insert("valueQuantity", bbt ? quantity(a.data.score, "/min", "blocks/min")
                                  : quantity(a.data.score, "{score}", "score"));
    bundle.add(uuid_for(key + "/assessment/" + std::to_string(a.id)), o);
  }

  for (const QuestionnaireResponse& q : record.questionnaires) {
    const std::string qkey = key + "/questionnaire/" + std::to_string(q.id);
    const QString qr_uuid = uuid_for(qkey);
    QJsonArray items;
    for (const auto& [item, value] : q.data.answers) {
      items.append(QJsonObject{{"linkId", qs(item)},
                               {"answer", QJsonArray{QJsonObject{{"valueDecimal", value}}}}});
    }
    QJsonObject qr{{"resourceType", "QuestionnaireResponse"},
                   {"questionnaire", "urn:egoreach:questionnaire:" + qs(q.data.instrument) + "|" +
                                         qs(q.data.instrument_version)},
                   {"status", "completed"},
                   {"subject", ref(patient_uuid)},
                   {"authored", when(q.answered_at_ms)}};
    if (!items.isEmpty())
      qr.insert("item", items);
    bundle.add(qr_uuid, qr);
    for (const auto& [scale, score] : q.data.scores) {
      const std::string code = "score-" + q.data.instrument + "-" + scale;
      QJsonObject o = observation(patient_uuid, QJsonObject{}, when(q.answered_at_ms));
      o.insert("code",
               QJsonObject{{"coding", QJsonArray{QJsonObject{{"system", kEgoReachCodeSystem},
                                                             {"code", qs(code)}}}},
                           {"text", qs(q.data.instrument + " " + scale + " score")}});
      o.insert("derivedFrom", QJsonArray{ref(qr_uuid)});
      o.insert("valueQuantity", quantity(score, "{score}", "score"));
      bundle.add(uuid_for(qkey + "/" + code), o);
    }
  }

  const QJsonObject doc = bundle.bundle(key, detail::now_ms());
  return QJsonDocument(doc).toJson(QJsonDocument::Indented).toStdString();
}

}  // namespace egoreach::db
