#pragma once
// Each sign's detection threshold (JND) of a staircase run, fitted on every answer of that
// sign (core/calibration/psychometric_fit.h): what the calibration page and the progress
// report show, with its standard error and censoring.

#include <optional>
#include <utility>
#include <vector>

#include "egoreach/core/calibration/psychometric_fit.h"
#include "egoreach/db/staircase_runs.h"

namespace egoreach::ui {

// One sign's answers of a staircase run (levels as |gamma| in dB) and their fit.
struct SignFit {
  std::vector<calibration::LevelAnswer> answers;
  std::optional<calibration::PsychometricFit> fit;
};
// The run's answers split by the sign of the gain presented: amplification (> 0 dB) and
// hindrance (< 0 dB); 0 dB trials count for both, as both staircases present them.
std::pair<SignFit, SignFit> fit_by_sign(const db::StaircaseRunData& run);

}  // namespace egoreach::ui
