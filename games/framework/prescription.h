#pragma once
// What the therapist prescribed for one session of one game: how many trials, the game's
// parameters, and the gain: the policy, its inputs (calibrated JNDs, earlier sessions) and
// the safety limits that always hold. Gains in dB (signed), JNDs |gamma| in dB.

#include <optional>

#include "egoreach/core/calibration/gain_policy.h"
#include "egoreach/core/distortion/distortion.h"
#include "framework/game_parameters.h"

namespace egoreach::games {

struct Prescription {
  int trials = 10;  // the session's trials (a calibration run may converge sooner)
  GameParameters parameters;
  calibration::GainPolicy policy = calibration::FixedGainPolicy{};
  calibration::SafetyLimits limits;
  calibration::GainInputs gain_inputs;
  // A range-limited distortion (exponential or cosine) played instead of the policy's
  // uniform gain, except by a procedure that sets its own stimulus (the calibration).
  std::optional<Distortion> shape;
  double max_trial_s = 60.0;  // a trial the game has not ended by then is a broken game
};

// The signed gain clamped into [-max_hindrance_db, +max_amplification_db].
double clamp_to_limits(double gain_db, const calibration::SafetyLimits& limits);

}  // namespace egoreach::games
