#pragma once
// A simulated patient answering the detection question from a known psychometric function
// (psychometric.h), for tests, demos, the efficiency study and headless sessions.
// criterion_bias_db models a response bias: a positive bias is a patient who reports a
// distortion only once it is larger than what they perceive (reluctant to say "no"), so the
// level where they answer "no" half of the time is threshold + bias. Estimators measure that
// reported level, which is what a therapist can observe.

#include <cstdint>

#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/calibration/psychometric.h"
#include "egoreach/core/calibration/seeded_rng.h"

namespace egoreach::calibration {

class SimulatedObserver {
 public:
  SimulatedObserver(const PsychometricFunction& function, double criterion_bias_db,
                    std::uint64_t seed);

  // One answer at level_db (|gamma| in dB), drawn with P(no) from the shifted function.
  Answer respond(double level_db);
  // P(no | level_db) this observer answers with.
  double probability_no(double level_db) const;
  // The level where this observer answers "no" half of the time: threshold + bias.
  double reported_threshold_db() const;
  const PsychometricFunction& function() const { return function_; }

 private:
  PsychometricFunction function_;
  double criterion_bias_db_ = 0.0;
  SeededRng rng_;
};

}  // namespace egoreach::calibration
