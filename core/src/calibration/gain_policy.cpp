#include "egoreach/core/calibration/gain_policy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace egoreach::calibration {

namespace {

// "+2.4 dB (x1.7)": the factor 10^(dB/10) of the thesis's convention beside the value.
std::string gain_text(double gain_db) {
  const double factor = std::pow(10.0, gain_db / 10.0);
  const char* factor_format = factor >= 10.0  ? "%+.1f dB (x%.0f)"
                              : factor >= 1.0 ? "%+.1f dB (x%.1f)"
                                              : "%+.1f dB (x%.2f)";
  char text[64];
  std::snprintf(text, sizeof text, factor_format, gain_db, factor);
  return text;
}

// A magnitude (a JND, a limit, a change): no sign, factor still shown.
std::string magnitude_text(double db) {
  std::string text = gain_text(db);
  return text.front() == '+' ? text.substr(1) : text;
}

std::string percent_text(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f %%", 100.0 * fraction);
  return text;
}

struct Proposal {
  double gain_db = 0.0;
  std::string why;
};

Result<Proposal> propose(const FixedGainPolicy& policy, const GainInputs&,
                         std::vector<NamedValue>& used) {
  if (!std::isfinite(policy.gain_db))
    return make_error("fixed policy: the gain is not finite");
  used.push_back({"prescribed_gain", policy.gain_db, "dB"});
  return Proposal{policy.gain_db, "fixed policy: prescribed " + gain_text(policy.gain_db)};
}

Result<Proposal> propose(const JndRelativeGainPolicy& policy, const GainInputs& inputs,
                         std::vector<NamedValue>& used) {
  if (!(policy.fraction_of_jnd >= 0.0 && policy.fraction_of_jnd <= 1.0)) {
    return make_error("JND-relative policy: the fraction of the JND must be in [0, 1], got " +
                      std::to_string(policy.fraction_of_jnd));
  }
  const bool amplify = policy.sign == DistortionSign::amplify;
  const std::optional<double>& jnd =
      amplify ? inputs.amplification_jnd_db : inputs.hindrance_jnd_db;
  const std::string which = amplify ? "amplification" : "hindrance";
  if (!jnd) {
    return make_error("JND-relative policy: the patient has no calibrated " + which +
                      " JND yet; run a calibration first or choose a fixed policy");
  }
  if (!(*jnd >= 0.0) || !std::isfinite(*jnd)) {
    return make_error("JND-relative policy: the " + which + " JND must be a finite |gain| >= 0");
  }
  const Censoring censoring =
      amplify ? inputs.amplification_jnd_censoring : inputs.hindrance_jnd_censoring;
  used.push_back({which + "_jnd", *jnd, "dB"});
  if (censoring != Censoring::none) {
    used.push_back({which + "_jnd_censored_" + to_string(censoring), 1.0, "flag"});
  }
  used.push_back({"fraction_of_jnd", policy.fraction_of_jnd, "fraction"});
  const std::string policy_text = "JND-relative policy: ";
  if (censoring == Censoring::below) {
    return Proposal{0.0, policy_text + "the " + which + " JND is below " + magnitude_text(*jnd) +
                             " (censored: every distortion presented was noticed down to " +
                             "there), so no gain is known to go unnoticed: " + gain_text(0.0) +
                             " until a calibration locates the JND"};
  }
  const double gain = sign_factor(policy.sign) * policy.fraction_of_jnd * *jnd;
  if (censoring == Censoring::above) {
    return Proposal{gain, policy_text + "the " + which + " JND is above " + magnitude_text(*jnd) +
                              " (censored: nothing was noticed up to there); " +
                              percent_text(policy.fraction_of_jnd) + " of that bound gives " +
                              gain_text(gain) + ", which stays below the JND"};
  }
  return Proposal{gain, policy_text + percent_text(policy.fraction_of_jnd) + " of the " + which +
                            " JND " + magnitude_text(*jnd) + " gives " + gain_text(gain)};
}

Result<Proposal> propose(const PerformanceGainPolicy& policy, const GainInputs& inputs,
                         std::vector<NamedValue>& used) {
  if (!(policy.target_success_rate > 0.0 && policy.target_success_rate < 1.0)) {
    return make_error("performance policy: the target success rate must be in (0, 1)");
  }
  if (!(policy.tolerance >= 0.0 && policy.tolerance < 1.0)) {
    return make_error("performance policy: the tolerance must be in [0, 1)");
  }
  if (!(policy.step_db > 0.0) || !std::isfinite(policy.step_db)) {
    return make_error("performance policy: the step must be a positive number of dB");
  }
  if (!std::isfinite(policy.initial_gain_db)) {
    return make_error("performance policy: the initial gain is not finite");
  }
  used.push_back({"target_success_rate", policy.target_success_rate, "fraction"});
  used.push_back({"tolerance", policy.tolerance, "fraction"});
  used.push_back({"step", policy.step_db, "dB"});
  if (inputs.history.empty()) {
    used.push_back({"initial_gain", policy.initial_gain_db, "dB"});
    return Proposal{policy.initial_gain_db, "performance policy: first session, initial " +
                                                gain_text(policy.initial_gain_db)};
  }
  const SessionOutcome& last = inputs.history.back();
  used.push_back({"last_session_trials", static_cast<double>(last.trials), "trials"});
  used.push_back({"last_session_successes", static_cast<double>(last.successes), "trials"});
  if (last.trials < policy.min_trials) {
    return Proposal{last.gain_db,
                    "performance policy: the last session had only " + std::to_string(last.trials) +
                        " trials, too few to judge: keeps " + gain_text(last.gain_db)};
  }
  const double rate = static_cast<double>(last.successes) / static_cast<double>(last.trials);
  used.push_back({"last_session_success_rate", rate, "fraction"});
  const std::string measured = "success " + percent_text(rate) + " against a target of " +
                               percent_text(policy.target_success_rate) + " +/- " +
                               percent_text(policy.tolerance);
  if (rate < policy.target_success_rate - policy.tolerance) {
    const double gain = last.gain_db + policy.step_db;
    return Proposal{gain, "performance policy: " + measured +
                              ", more help: " + gain_text(last.gain_db) + " + " +
                              magnitude_text(policy.step_db) + " = " + gain_text(gain)};
  }
  if (rate > policy.target_success_rate + policy.tolerance) {
    const double gain = last.gain_db - policy.step_db;
    return Proposal{gain, "performance policy: " + measured +
                              ", less help: " + gain_text(last.gain_db) + " - " +
                              magnitude_text(policy.step_db) + " = " + gain_text(gain)};
  }
  return Proposal{last.gain_db, "performance policy: " + measured + ", on target: keeps " +
                                    gain_text(last.gain_db)};
}

}  // namespace

Status validate(const SafetyLimits& limits) {
  if (!(limits.max_amplification_db >= 0.0) || !std::isfinite(limits.max_amplification_db)) {
    return make_error("safety limits: the maximum amplification must be a finite dB value >= 0");
  }
  if (!(limits.max_hindrance_db >= 0.0) || !std::isfinite(limits.max_hindrance_db)) {
    return make_error("safety limits: the maximum hindrance must be a finite dB value >= 0");
  }
  if (!(limits.max_change_db > 0.0) || !std::isfinite(limits.max_change_db)) {
    return make_error("safety limits: the maximum change between sessions must be > 0 dB");
  }
  return {};
}

const char* policy_name(const GainPolicy& policy) {
  switch (policy.index()) {
    case 0:
      return "fixed";
    case 1:
      return "jnd-relative";
    default:
      return "performance";
  }
}

Result<GainDecision> decide_session_gain(const GainPolicy& policy, const SafetyLimits& limits,
                                         const GainInputs& inputs) {
  if (Status status = validate(limits); !status)
    return make_error(status.error());
  for (std::size_t i = 0; i < inputs.history.size(); ++i) {
    const SessionOutcome& s = inputs.history[i];
    if (s.trials < 0 || s.successes < 0 || s.successes > s.trials || !std::isfinite(s.gain_db)) {
      return make_error("session history entry " + std::to_string(i + 1) +
                        ": needs 0 <= successes <= trials and a finite gain");
    }
  }

  GainDecision decision;
  decision.policy = policy_name(policy);
  Result<Proposal> proposal =
      std::visit([&](const auto& p) { return propose(p, inputs, decision.inputs); }, policy);
  if (!proposal)
    return make_error(proposal.error());
  decision.proposed_gain_db = proposal.value().gain_db;
  std::string reason = proposal.value().why;

  const bool first_session = inputs.history.empty();
  const double previous_db = first_session ? 0.0 : inputs.history.back().gain_db;
  decision.inputs.push_back({"previous_gain", previous_db, "dB"});
  decision.inputs.push_back({"max_amplification", limits.max_amplification_db, "dB"});
  decision.inputs.push_back({"max_hindrance", limits.max_hindrance_db, "dB"});
  decision.inputs.push_back({"max_change", limits.max_change_db, "dB"});

  const double lowest = -limits.max_hindrance_db;
  const double highest = limits.max_amplification_db;
  double gain = decision.proposed_gain_db;
  std::vector<std::string> notes;

  // The change limit first, then the absolute limits: the absolute limits are the last word,
  // so they hold even when a tightened prescription leaves the previous gain outside them.
  const double change_lo = previous_db - limits.max_change_db;
  const double change_hi = previous_db + limits.max_change_db;
  if (gain < change_lo || gain > change_hi) {
    gain = std::clamp(gain, change_lo, change_hi);
    notes.push_back("limited to " + gain_text(gain) + " by the maximum change of " +
                    magnitude_text(limits.max_change_db) + " per session from " +
                    (first_session ? std::string("0 dB (first session, no distortion)")
                                   : "the previous " + gain_text(previous_db)));
  }
  if (gain > highest) {
    gain = highest;
    notes.push_back("capped at the maximum amplification " + gain_text(highest));
  } else if (gain < lowest) {
    gain = lowest;
    notes.push_back("capped at the maximum hindrance " + gain_text(lowest));
  }
  if (std::abs(gain - previous_db) > limits.max_change_db * (1.0 + 1e-12)) {
    notes.push_back(
        "the previous gain lies outside the current limits, which take precedence "
        "over the maximum change");
  }
  decision.gain_db = gain;
  decision.limited = !notes.empty();
  if (notes.empty()) {
    reason += "; within the safety limits (" + gain_text(lowest) + " to " + gain_text(highest) +
              ", change at most " + magnitude_text(limits.max_change_db) + ")";
  } else {
    for (const std::string& note : notes)
      reason += "; " + note;
  }
  reason += ". Session gain: " + gain_text(gain) + ".";
  decision.reason = std::move(reason);
  return decision;
}

}  // namespace egoreach::calibration
