#include "programs/program_checks.h"

#include <cmath>
#include <numbers>

#include <QCoreApplication>
#include <QLocale>

#include "common/display_text.h"
#include "egoreach/core/calibration/gain_policy.h"
#include "egoreach/core/distortion/distortion.h"
#include "egoreach/db/program_gain.h"

namespace egoreach::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("egoreach::ui", text);
}

bool in_range(double value_db) {
  return std::isfinite(value_db) && std::abs(value_db) <= kMaxProgramGain_db;
}

QString number(double value, int decimals) {
  return QLocale().toString(value, 'f', decimals);
}

// The distortion function's fields (errors) and what they mean for the patient (warnings).
void check_distortion(const db::ProgramData& p, ProgramCheck& check) {
  if (p.distortion == "uniform")
    return;
  if (p.distortion != "exponential" && p.distortion != "cosine") {
    check.errors[QStringLiteral("distortion")] = tr("Choose a distortion function.");
    return;
  }
  const bool cosine = p.distortion == "cosine";
  const double max_strength = cosine ? kMaxAbsCosineStrengthM : kMaxAbsExponentialStrength;
  if (!std::isfinite(p.strength) || std::abs(p.strength) > max_strength)
    check.errors[QStringLiteral("strength")] =
        cosine ? tr("Between -%1 and +%1 m.").arg(number(max_strength, 1))
               : tr("Between -%1 and +%1.").arg(number(max_strength, 0));
  if (!std::isfinite(p.action_range_m) || p.action_range_m < kMinActionRangeM ||
      p.action_range_m > kMaxActionRangeM)
    check.errors[QStringLiteral("action_range_m")] =
        tr("Between %1 and %2 m.").arg(number(kMinActionRangeM, 2), number(kMaxActionRangeM, 0));
  if (p.gain_policy != "fixed")
    check.errors[QStringLiteral("gain_policy")] =
        tr("The gain policies adapt a uniform gain: an exponential or cosine distortion takes "
           "the fixed policy.");
  if (p.gain_db != 0.0)
    check.errors[QStringLiteral("gain_db")] =
        tr("An exponential or cosine distortion has no uniform gain: set it to 0 dB.");
  if (!check.ok())
    return;
  if (p.strength == 0.0)
    check.warnings << tr("A strength of 0 leaves the movement as it is.");
  if (cosine && !cosine_backward_warning(p.strength, p.action_range_m).empty())
    check.warnings << tr("The cosine strength %1 m is beyond the action range / pi (%2 m): the "
                         "displayed hand will move backwards while the real hand moves forwards.")
                          .arg(number(p.strength, 3),
                               number(p.action_range_m / std::numbers::pi, 3));
  if (p.strength > 0.0 && p.max_gain_db <= 0.0)
    check.warnings << tr("The distortion amplifies the movement but the safety limits allow no "
                         "amplification (highest gain %1).")
                          .arg(gain_text(p.max_gain_db));
  if (p.strength < 0.0 && p.min_gain_db >= 0.0)
    check.warnings << tr("The distortion hinders the movement but the safety limits allow no "
                         "hindrance (lowest gain %1).")
                          .arg(gain_text(p.min_gain_db));
}

}  // namespace

ProgramCheck check_program(const db::ProgramData& p, const PatientThreshold& threshold) {
  ProgramCheck check;
  if (QString::fromStdString(p.name).trimmed().isEmpty())
    check.errors[QStringLiteral("name")] = tr("Give the program a name.");
  if (p.games.empty())
    check.errors[QStringLiteral("games")] = tr("Choose at least one game.");
  if (p.sessions_per_week < 1 || p.sessions_per_week > 21)
    check.errors[QStringLiteral("sessions_per_week")] = tr("Between 1 and 21 sessions a week.");
  if (p.trials_per_session < 1 || p.trials_per_session > 1000)
    check.errors[QStringLiteral("trials_per_session")] = tr("Between 1 and 1000 trials a session.");
  if (p.gain_policy != "fixed" && p.gain_policy != "below_jnd" && p.gain_policy != "progressive")
    check.errors[QStringLiteral("gain_policy")] = tr("Choose a gain policy.");
  for (const auto& [key, value] : {std::pair{QStringLiteral("gain_db"), p.gain_db},
                                   std::pair{QStringLiteral("min_gain_db"), p.min_gain_db},
                                   std::pair{QStringLiteral("max_gain_db"), p.max_gain_db}}) {
    if (!in_range(value))
      check.errors[key] = tr("Between -20 and +20 dB.");
  }
  if (!check.errors.count(QStringLiteral("min_gain_db")) && p.min_gain_db > 0.0)
    check.errors[QStringLiteral("min_gain_db")] =
        tr("The lowest gain is a hindrance limit: 0 dB or below.");
  if (!check.errors.count(QStringLiteral("max_gain_db")) && p.max_gain_db < 0.0)
    check.errors[QStringLiteral("max_gain_db")] =
        tr("The highest gain is an amplification limit: 0 dB or above.");
  if (check.ok() && (p.gain_db < p.min_gain_db || p.gain_db > p.max_gain_db))
    check.errors[QStringLiteral("gain_db")] =
        tr("The gain must lie within the safety limits (%1 to %2).")
            .arg(gain_text(p.min_gain_db), gain_text(p.max_gain_db));
  if (p.gain_policy == "below_jnd" && !threshold.amplification_jnd_db)
    check.errors[QStringLiteral("gain_policy")] =
        tr("This policy needs the patient's JND: calibrate the patient first.");
  check_distortion(p, check);
  if (!check.ok() || p.distortion != "uniform")
    return check;

  const std::optional<double>& jnd = threshold.amplification_jnd_db;
  if (jnd && p.gain_policy != "below_jnd" && p.gain_db > *jnd &&
      threshold.censoring != calibration::Censoring::above)
    check.warnings << tr("The gain %1 is above the patient's JND (%2): the patient will "
                         "probably notice the distortion.")
                          .arg(gain_text(p.gain_db), gain_text(*jnd));
  if (jnd && p.max_gain_db > *jnd && threshold.censoring != calibration::Censoring::above)
    check.warnings << tr("The highest gain allowed (%1) is above the patient's JND (%2).")
                          .arg(gain_text(p.max_gain_db), gain_text(*jnd));
  if (p.gain_policy == "below_jnd" && jnd) {
    calibration::GainInputs inputs;
    inputs.amplification_jnd_db = jnd;
    inputs.amplification_jnd_censoring = threshold.censoring;
    // Only the absolute limits: the change limit between sessions is expected to slow the
    // first sessions down, it does not contradict the policy.
    calibration::SafetyLimits limits = db::program_safety_limits(p);
    limits.max_change_db = 2 * kMaxProgramGain_db;
    auto decision = calibration::decide_session_gain(db::program_gain_policy(p), limits, inputs);
    if (decision && decision.value().limited)
      check.warnings << tr("The safety limits cut the policy's gain: it proposes %1, the "
                           "limits allow at most %2.")
                            .arg(gain_text(decision.value().proposed_gain_db),
                                 gain_text(decision.value().gain_db));
  }
  if (p.gain_policy == "progressive" && p.min_gain_db == p.max_gain_db)
    check.warnings << tr(
        "The safety limits leave a single gain: a performance-based policy "
        "cannot adapt it.");
  return check;
}

}  // namespace egoreach::ui
