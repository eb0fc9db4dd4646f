#include "egoreach/db/csv_export.h"

#include <cstdio>
#include <map>
#include <sstream>

#include <QDateTime>

#include "egoreach/db/assessments.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patient_record.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"

namespace egoreach::db {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);  // C locale: '.' decimal point
  return buf;
}
std::string num(const std::optional<double>& v) {
  return v ? num(*v) : std::string();
}
std::string integer(std::int64_t v) {
  return std::to_string(v);
}
std::string iso_time(std::int64_t ms) {
  return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString(Qt::ISODateWithMs).toStdString();
}

class Table {
 public:
  explicit Table(std::vector<std::string> header) { row(header); }
  void row(const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i > 0)
        out_ += ',';
      out_ += csv_field(fields[i]);
    }
    out_ += "\r\n";
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

}  // namespace

std::string csv_field(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos)
    return value;
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"')
      out += '"';
    out += c;
  }
  out += '"';
  return out;
}

Result<CsvExport> export_patient_csv(const Database& db, const Principal& who,
                                     std::int64_t patient_id, bool identified) {
  auto loaded = load_patient_record(db, who, patient_id);
  if (!loaded)
    return make_error(loaded.error());
  const PatientRecord& record = loaded.value();

  const std::string pseudonym = record.patient.data.pseudonym;
  const std::string name = record.patient.data.full_name.value_or("");
  auto id_columns = [&](std::vector<std::string> header) {
    header.insert(header.begin(), "pseudonym");
    if (identified)
      header.insert(header.begin() + 1, "full_name");
    return header;
  };
  auto id_values = [&](std::vector<std::string> row) {
    row.insert(row.begin(), pseudonym);
    if (identified)
      row.insert(row.begin() + 1, name);
    return row;
  };

  // Each session with the distortion its program prescribed.
  auto programs = ProgramRepository(db).list_for_patient(who, patient_id);
  if (!programs)
    return make_error(programs.error());
  std::map<std::int64_t, ProgramData> program_of;
  for (const Program& p : programs.value())
    program_of[p.id] = p.data;

  CsvExport out;
  Table s(id_columns({"session_id", "game", "status", "started_at", "ended_at", "program_id",
                      "distortion", "strength", "action_range_m"}));
  for (const Session& x : record.sessions) {
    const auto program = x.program_id ? program_of.find(*x.program_id) : program_of.end();
    const bool shaped = program != program_of.end() && program->second.distortion != "uniform";
    s.row(id_values({integer(x.id), x.game, std::string(session_status_name(x.status)),
                     iso_time(x.started_at_ms), x.ended_at_ms ? iso_time(*x.ended_at_ms) : "",
                     x.program_id ? integer(*x.program_id) : "",
                     program != program_of.end() ? program->second.distortion : "",
                     shaped ? num(program->second.strength) : "",
                     shaped ? num(program->second.action_range_m) : ""}));
  }
  out.sessions = s.take();

  Table t(
      id_columns({"session_id", "trial_index", "started_at", "ended_at", "target_x_m", "target_y_m",
                  "target_z_m", "gain_db", "success", "movement_time_s", "peak_speed_m_s",
                  "path_length_ratio", "sparc", "ldlj", "detected", "details"}));
  for (const Trial& x : record.trials) {
    const TrialRecord& r = x.record;
    t.row(id_values({integer(r.session_id), integer(r.trial_index), iso_time(r.started_at_ms),
                     iso_time(r.ended_at_ms), num(r.target_pos_world_m.x),
                     num(r.target_pos_world_m.y), num(r.target_pos_world_m.z), num(r.gain_db),
                     r.success ? "1" : "0", num(r.movement_time_s), num(r.peak_speed_m_s),
                     num(r.path_length_ratio), num(r.sparc), num(r.ldlj),
                     r.detected ? (*r.detected ? "1" : "0") : "", r.details_json.value_or("")}));
  }
  out.trials = t.take();

  Table c(id_columns({"kind", "instrument", "scale", "score", "unit", "at", "session_id"}));
  // The body's dimensions: kind body, instrument how they were taken (tape, calibration).
  if (const auto body = measured_body(record.patient.data)) {
    const std::string source = record.patient.data.body_source;
    const std::string at = iso_time(record.patient.updated_at_ms);
    for (const auto& [scale, value] :
         {std::pair{"stature", body->stature_m},
          std::pair{"shoulder_width", body->shoulder_width_m},
          std::pair{"upper_arm", body->upper_arm_m}, std::pair{"forearm", body->forearm_m}}) {
      c.row(id_values({"body", source, scale, num(value), "m", at, ""}));
    }
  }
  for (const QuestionnaireResponse& q : record.questionnaires) {
    for (const auto& [scale, score] : q.data.scores) {
      c.row(id_values({"questionnaire", q.data.instrument, scale, num(score), "score",
                       iso_time(q.answered_at_ms),
                       q.data.session_id ? integer(*q.data.session_id) : ""}));
    }
  }
  for (const Assessment& a : record.assessments) {
    c.row(id_values({"clinical_assessment", a.data.instrument, a.data.side, num(a.data.score),
                     a.data.instrument == "box_and_block" ? "blocks/min" : "score",
                     iso_time(a.assessed_at_ms), ""}));
  }
  for (const StaircaseRun& r : record.staircases) {
    // A censored JND is a bound: scale jnd_censored_below (the JND lies below the score)
    // or jnd_censored_above.
    const std::string scale = r.data.jnd_censoring == calibration::Censoring::none
                                  ? std::string("jnd")
                                  : std::string("jnd_censored_") + to_string(r.data.jnd_censoring);
    c.row(
        id_values({"jnd", r.data.method, scale, num(r.data.jnd_db), "dB", iso_time(r.created_at_ms),
                   r.data.session_id ? integer(*r.data.session_id) : ""}));
  }
  out.scores = c.take();
  return out;
}

}  // namespace egoreach::db
