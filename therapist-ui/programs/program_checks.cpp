#include "programs/program_checks.h"

#include <cmath>

#include <QCoreApplication>

#include "common/display_text.h"
#include "egoreach/core/calibration/gain_policy.h"
#include "egoreach/db/program_gain.h"

namespace egoreach::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("egoreach::ui", text);
}

bool in_range(double value_db) {
  return std::isfinite(value_db) && std::abs(value_db) <= kMaxProgramGain_db;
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
  if (!check.ok())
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
