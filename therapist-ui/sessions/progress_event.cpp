#include "sessions/progress_event.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace egoreach::ui {
namespace {

std::optional<double> optional_number(const QJsonObject& o, const char* key) {
  const QJsonValue v = o.value(QLatin1String(key));
  return v.isDouble() ? std::optional<double>(v.toDouble()) : std::nullopt;
}

}  // namespace

std::optional<ProgressEvent> parse_progress_line(const QString& line) {
  if (!line.startsWith(QLatin1Char('{')))
    return std::nullopt;
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(line.toUtf8(), &error);
  if (error.error != QJsonParseError::NoError || !doc.isObject())
    return std::nullopt;
  const QJsonObject o = doc.object();
  const QString event = o.value(QStringLiteral("event")).toString();
  ProgressEvent e;
  e.session_id = o.value(QStringLiteral("session")).toInteger();
  e.trials = o.value(QStringLiteral("trials")).toInt();
  e.committed = o.value(QStringLiteral("committed")).toInt();
  e.gain_db = o.value(QStringLiteral("gain_db")).toDouble();
  e.trial.session_id = e.session_id;
  e.trial.trial_index = o.value(QStringLiteral("trial")).toInt() - 1;
  if (event == QStringLiteral("session")) {
    e.kind = ProgressEvent::Kind::kSession;
    e.policy = o.value(QStringLiteral("policy")).toString();
    e.reason = o.value(QStringLiteral("reason")).toString();
  } else if (event == QStringLiteral("target")) {
    e.kind = ProgressEvent::Kind::kTarget;
    e.target = o.value(QStringLiteral("target")).toString();
    e.trial.target_pos_world_m = {o.value(QStringLiteral("x_m")).toDouble(),
                                  o.value(QStringLiteral("y_m")).toDouble(),
                                  o.value(QStringLiteral("z_m")).toDouble()};
  } else if (event == QStringLiteral("trial")) {
    e.kind = ProgressEvent::Kind::kTrial;
    e.trial.success = o.value(QStringLiteral("success")).toBool();
    e.trial.gain_db = e.gain_db;
    e.trial.movement_time_s = optional_number(o, "movement_time_s");
    e.trial.peak_speed_m_s = optional_number(o, "peak_speed_m_s");
    e.trial.path_length_ratio = optional_number(o, "path_length_ratio");
    e.trial.sparc = optional_number(o, "sparc");
  } else if (event == QStringLiteral("end")) {
    e.kind = ProgressEvent::Kind::kEnd;
    e.status = o.value(QStringLiteral("status")).toString();
  } else {
    return std::nullopt;
  }
  if (e.session_id <= 0)
    return std::nullopt;
  return e;
}

}  // namespace egoreach::ui
