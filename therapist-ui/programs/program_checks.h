#pragma once
// What a prescription must satisfy before it is stored (errors, keyed by field) and what
// the therapist should know before storing it (warnings): a gain the patient will notice,
// safety limits that contradict the policy, a JND-relative policy without a JND, a cosine
// strength that moves the hand backwards, a distortion the limits forbid.

#include <map>
#include <optional>

#include <QString>
#include <QStringList>

#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/db/programs.h"

namespace egoreach::ui {

// Field keys: name, games, sessions_per_week, trials_per_session, gain_policy, gain_db,
// min_gain_db, max_gain_db, distortion, strength, action_range_m.
struct ProgramCheck {
  std::map<QString, QString> errors;
  QStringList warnings;
  bool ok() const { return errors.empty(); }
};

inline constexpr double kMaxProgramGain_db = 20.0;  // the product's range, as egoreach-cli

struct PatientThreshold {
  std::optional<double> amplification_jnd_db;
  calibration::Censoring censoring = calibration::Censoring::none;
};

ProgramCheck check_program(const db::ProgramData& program, const PatientThreshold& threshold);

}  // namespace egoreach::ui
