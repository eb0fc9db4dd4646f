#include "common/display_text.h"

#include <cmath>

#include <QCoreApplication>
#include <QDateTime>
#include <QLocale>

namespace egoreach::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("egoreach::ui", text);
}

}  // namespace

QString gain_text(double gain_db) {
  const double factor = std::pow(10.0, gain_db / 10.0);
  return tr("%1 dB (×%2)")
      .arg(QLocale().toString(gain_db, 'f', 1).prepend(gain_db > 0 ? QStringLiteral("+") : ""))
      .arg(QLocale().toString(factor, 'f', factor < 10 ? 2 : 1));
}

QString date_text(std::int64_t ms) {
  return QLocale().toString(QDateTime::fromMSecsSinceEpoch(ms), QLocale::ShortFormat);
}

QString optional_number(const std::optional<double>& value, int decimals) {
  return value ? QLocale().toString(*value, 'f', decimals) : QStringLiteral("–");
}

QString side_text(const std::string& code) {
  if (code == "left")
    return tr("left");
  if (code == "right")
    return tr("right");
  if (code == "both")
    return tr("both");
  return tr("none");
}

QString handedness_text(const std::string& code) {
  if (code == "left")
    return tr("left-handed");
  if (code == "right")
    return tr("right-handed");
  if (code == "ambidextrous")
    return tr("ambidextrous");
  return tr("unknown");
}

QString sex_text(const std::string& code) {
  if (code == "female")
    return tr("female");
  if (code == "male")
    return tr("male");
  if (code == "other")
    return tr("other");
  return tr("unknown");
}

QString policy_text(const std::string& code) {
  if (code == "below_jnd")
    return tr("80 % of the JND (unnoticed help)");
  if (code == "progressive")
    return tr("performance-based");
  return tr("fixed gain");
}

QString distortion_text(const std::string& code) {
  if (code == "exponential")
    return tr("exponential, near the body");
  if (code == "cosine")
    return tr("cosine, near the body");
  return tr("uniform gain");
}

QString role_text(const std::string& code) {
  if (code == "administrator")
    return tr("administrator");
  if (code == "therapist")
    return tr("therapist");
  return tr("patient kiosk");
}

QString status_text(const std::string& code) {
  if (code == "active")
    return tr("running");
  if (code == "completed")
    return tr("completed");
  if (code == "aborted")
    return tr("failed");
  if (code == "stopped")
    return tr("stopped");
  if (code == "planned")
    return tr("planned");
  if (code == "cancelled")
    return tr("cancelled");
  return tr("interrupted");
}

}  // namespace egoreach::ui
