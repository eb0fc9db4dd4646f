#pragma once
// How stored values read on screen: translated names of the database's codes (sides,
// handedness, roles, statuses, policies), dates in the user's locale, and gains in dB with
// their factor 10^(dB/10) beside them (SPEC section 3: +3 dB = x2.0).

#include <cstdint>
#include <optional>
#include <string>

#include <QString>

namespace egoreach::ui {

inline QString qs(const std::string& text) {
  return QString::fromStdString(text);
}

QString gain_text(double gain_db);   // "+3.0 dB (×2.0)"
QString date_text(std::int64_t ms);  // the locale's short date and time
QString optional_number(const std::optional<double>& value, int decimals);  // "–" when empty
QString side_text(const std::string& code);        // left, right, both, none
QString handedness_text(const std::string& code);  // left, right, ambidextrous, unknown
QString sex_text(const std::string& code);         // female, male, other, unknown
QString policy_text(const std::string& code);      // fixed, below_jnd, progressive
// A program's distortion function: uniform, exponential, cosine.
QString distortion_text(const std::string& code);
QString role_text(const std::string& code);    // administrator, therapist, patient_kiosk
QString status_text(const std::string& code);  // active, completed, aborted, interrupted

}  // namespace egoreach::ui
