#pragma once
// The gain of each session (SPEC section 5): a policy proposes a gain, then the therapist's
// safety limits are applied (they always hold), and the decision keeps its inputs and a
// human-readable reason that shows the factor 10^(dB/10) beside every dB value.
// Gains are signed dB (+ amplifies, - hinders); JNDs are |gamma| in dB.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "egoreach/core/calibration/distortion_sign.h"
#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/result.h"

namespace egoreach::calibration {

struct SafetyLimits {
  double max_amplification_db = 6.0;  // highest gain allowed, dB (>= 0)
  double max_hindrance_db = 3.0;      // gain never below -max_hindrance_db, dB (>= 0)
  double max_change_db = 1.0;         // largest |gain - previous session's gain|, dB (> 0)
};

// Errors naming the field: negative maxima, non-positive change, non-finite values.
Status validate(const SafetyLimits& limits);

// Always the same gain.
struct FixedGainPolicy {
  double gain_db = 0.0;
};

// A fraction of the patient's JND of one sign, e.g. 80 % of the amplification JND, so that
// the help stays below what the patient notices. A censored JND (jnd_estimate.h) is used
// only as far as it is sure to stay unnoticed: censored above a bound B (nothing was
// noticed up to B), the fraction of B, which is below the JND, never more; censored below
// B (every distortion presented was noticed down to B), 0 dB, since no positive gain is
// known to go unnoticed, until a calibration locates the JND.
struct JndRelativeGainPolicy {
  DistortionSign sign = DistortionSign::amplify;
  double fraction_of_jnd = 0.8;  // in [0, 1]: above 1 the distortion would be noticed
};

// Raises the gain (more help) when the last session's success rate was below the target
// band, lowers it when above, keeps it inside the band.
struct PerformanceGainPolicy {
  double target_success_rate = 0.7;  // in (0, 1)
  double tolerance = 0.1;            // half-width of the band around the target
  double step_db = 0.5;              // change per session, dB (> 0)
  double initial_gain_db = 0.0;      // first session's proposal
  int min_trials = 5;                // a session with fewer trials keeps the gain
};

using GainPolicy = std::variant<FixedGainPolicy, JndRelativeGainPolicy, PerformanceGainPolicy>;

const char* policy_name(const GainPolicy& policy);

struct SessionOutcome {
  double gain_db = 0.0;  // gain used in that session
  int trials = 0;
  int successes = 0;
};

struct GainInputs {
  std::optional<double> amplification_jnd_db;  // |gamma|, from the latest calibration
  std::optional<double> hindrance_jnd_db;      // |gamma|, from the latest calibration
  // When a JND above is a bound (the calibration's answers did not locate it).
  Censoring amplification_jnd_censoring = Censoring::none;
  Censoring hindrance_jnd_censoring = Censoring::none;
  std::vector<SessionOutcome> history;  // earlier sessions, oldest first
};

struct NamedValue {
  std::string name;
  double value = 0.0;
  std::string unit;  // "dB", "fraction", "trials"...
};

struct GainDecision {
  double gain_db = 0.0;            // the gain to use, inside the safety limits
  double proposed_gain_db = 0.0;   // the policy's value before the limits
  std::string policy;              // policy_name()
  bool limited = false;            // a safety limit changed the proposal
  std::vector<NamedValue> inputs;  // everything the decision used
  std::string reason;              // for the therapist, factor beside every dB value
};

// The first session's change is counted from 0 dB (no distortion). When the limits were
// tightened below the previous gain, the absolute limits win over the change limit (and the
// reason says so). Errors: invalid limits or policy, a JND-relative policy without a
// calibration of that sign, a history entry with successes outside [0, trials].
Result<GainDecision> decide_session_gain(const GainPolicy& policy, const SafetyLimits& limits,
                                         const GainInputs& inputs);

}  // namespace egoreach::calibration
