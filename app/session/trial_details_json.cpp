#include "session/trial_details_json.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

namespace egoreach::session {
namespace {

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

QJsonValue number(double v) {
  return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonValue number(const std::optional<double>& v) {
  return v ? number(*v) : QJsonValue(QJsonValue::Null);
}

// Positions come from single-precision tracking: a coordinate that is exactly a float is
// written as the shortest decimal of that float (0.3, not 0.30000001192092896), which reads
// back as the same float and halves the text; any other value keeps its full double.
QJsonValue coordinate(double v) {
  if (!std::isfinite(v))
    return QJsonValue(QJsonValue::Null);
  const float f = static_cast<float>(v);
  if (static_cast<double>(f) != v)
    return QJsonValue(v);
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf - 1, f).ptr;
  *end = '\0';
  return QJsonValue(std::strtod(buf, nullptr));
}

template <typename Vec>
QJsonArray position(const Vec& p) {
  return QJsonArray{coordinate(static_cast<double>(p.x)), coordinate(static_cast<double>(p.y)),
                    coordinate(static_cast<double>(p.z))};
}

QJsonObject rules(const metrics::MetricsOptions& o) {
  return QJsonObject{
      {"movement", QJsonObject{{"onset_offset_rule", text(metrics::describe(o.movement))},
                               {"speed_threshold_fraction", o.movement.speed_threshold_fraction},
                               {"min_duration_s", o.movement.min_duration_s}}},
      {"filter",
       QJsonObject{{"rule", text(metrics::describe(o.filter))}, {"cutoff_hz", o.filter.cutoff_hz}}},
      {"dropouts", QJsonObject{{"max_gap_s", o.dropouts.max_gap_s},
                               {"min_valid_samples", o.dropouts.min_valid_samples}}},
      {"speed_peaks", QJsonObject{{"rule", text(metrics::describe(o.peaks))},
                                  {"min_prominence_fraction", o.peaks.min_prominence_fraction}}},
      {"sparc", QJsonObject{{"pad_level", o.sparc.pad_level},
                            {"cutoff_hz", o.sparc.cutoff_hz},
                            {"amplitude_threshold", o.sparc.amplitude_threshold}}},
  };
}

QJsonValue reach_metrics(const std::optional<metrics::ReachMetrics>& m) {
  if (!m)
    return QJsonValue(QJsonValue::Null);
  return QJsonObject{
      {"onset_time_s", number(m->onset_time_s)},
      {"offset_time_s", number(m->offset_time_s)},
      {"reaction_time_s", number(m->reaction_time_s)},
      {"movement_time_s", number(m->movement_time_s)},
      {"peak_speed_m_per_s", number(m->peak_speed_m_per_s)},
      {"path_length_m", number(m->path_length_m)},
      {"path_length_ratio", number(m->path_length_ratio)},
      {"speed_peaks", m->speed_peaks},
      {"initial_direction_error_rad", number(m->initial_direction_error_rad)},
      {"end_point_error_m", number(m->end_point_error_m)},
      {"trunk_displacement_m", number(m->trunk_displacement_m)},
      {"sparc", number(m->sparc)},
      {"ldlj", number(m->ldlj)},
      {"dropped_samples", m->dropped_samples},
      {"longest_gap_s", number(m->longest_gap_s)},
      {"rules", rules(m->options)},
  };
}

QJsonObject target(const task::TargetRecord& t) {
  return QJsonObject{
      {"role", task::to_string(t.role)},
      {"name", text(t.name)},
      {"position_world_m", position(t.position_world_m)},
      {"shown_s", number(t.shown_s)},
      {"contact_s", number(t.contact_s)},
      {"activated_s", number(t.activated_s)},
  };
}

QJsonObject reach(const task::ReachRecord& r) {
  return QJsonObject{
      {"target", r.target},
      {"start_s", number(r.start_s)},
      {"end_s", number(r.end_s)},
      {"target_world_m", position(r.target_world_m)},
      {"real", reach_metrics(r.real)},
      {"real_error", text(r.real_error)},
      {"displayed", reach_metrics(r.displayed)},
      {"displayed_error", text(r.displayed_error)},
  };
}

QJsonObject trajectory(const metrics::Trajectory& samples) {
  QJsonArray times, palms;
  for (const metrics::TrajectorySample& s : samples) {
    times.append(number(s.time_s));
    palms.append(position(s.position_m));
  }
  return QJsonObject{{"time_s", times}, {"palm_world_m", palms}};
}

}  // namespace

std::string trial_details_json(const task::TrialRecord& record) {
  QJsonArray targets, reaches;
  for (const task::TargetRecord& t : record.targets)
    targets.append(target(t));
  for (const task::ReachRecord& r : record.reaches)
    reaches.append(reach(r));
  QJsonValue answer(QJsonValue::Null);
  if (record.answer)
    answer =
        *record.answer == calibration::Answer::yes ? QStringLiteral("yes") : QStringLiteral("no");
  const QJsonObject details{
      {"format", kTrialDetailsFormat},
      {"version", kTrialDetailsVersion},
      {"sequence", calibration::to_string(record.sequence)},
      {"handedness", task::to_string(record.handedness)},
      {"gain_db", number(record.gain_db)},
      {"start_s", number(record.start_s)},
      {"t1_dwell_s", number(record.t1_dwell_s)},
      {"success", record.success},
      {"timed_out", record.timed_out},
      {"question_s", number(record.question_s)},
      {"answered_s", number(record.answered_s)},
      {"answer", answer},
      {"targets", targets},
      {"reaches", reaches},
      {"displayed_hand", trajectory(record.displayed_hand)},
  };
  return QJsonDocument(details).toJson(QJsonDocument::Compact).toStdString();
}

}  // namespace egoreach::session
