#pragma once
// The calibration run of the thesis (section 4.4): one up/down staircase per combination of
// sign (+/-), start value (0 or 9 dB) and target sequence (the four orders of SPEC section
// 4), interleaved in a seeded random order in which no staircase is presented twice in a
// row while another one is still running. Two familiarisation staircases come first, at a
// constant distortion (0 dB, then a large gain): their answers are recorded, flagged, and
// never enter an estimate. The same configuration and seed replay the same run.

#include <cstdint>
#include <optional>
#include <vector>

#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/calibration/distortion_sign.h"
#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/calibration/psychometric_fit.h"
#include "egoreach/core/calibration/seeded_rng.h"
#include "egoreach/core/calibration/staircase.h"
#include "egoreach/core/result.h"

namespace egoreach::calibration {

enum class TargetSequence { chest_air_chest, leg_air_leg, chest_leg_chest, leg_chest_leg };

const char* to_string(TargetSequence sequence);

struct StaircaseCondition {
  DistortionSign sign = DistortionSign::amplify;
  double start_db = 0.0;  // |gamma|
  TargetSequence sequence = TargetSequence::chest_air_chest;
};

struct CalibrationRunConfig {
  std::vector<DistortionSign> signs{DistortionSign::amplify, DistortionSign::hinder};
  std::vector<double> start_levels_db{0.0, 9.0};
  std::vector<TargetSequence> sequences{
      TargetSequence::chest_air_chest, TargetSequence::leg_air_leg, TargetSequence::chest_leg_chest,
      TargetSequence::leg_chest_leg};
  // Rules of every staircase; start_db is replaced by each condition's start value.
  StaircaseConfig staircase = thesis_staircase_config(0.0);
  int familiarisation_trials = 3;              // per familiarisation staircase; 0 skips them
  double familiarisation_large_gain_db = 9.0;  // signed gain of the second one
  std::uint64_t seed = 1;
};

// Errors naming the field: no sign/start/sequence, a bad staircase, negative trials.
Status validate(const CalibrationRunConfig& config);

// Familiarisation staircases are numbered -1 (0 dB) and -2 (the large gain).
inline constexpr int kFamiliarisationNoGain = -1;
inline constexpr int kFamiliarisationLargeGain = -2;

struct CalibrationTrial {
  int staircase = 0;  // index into conditions(), or a kFamiliarisation* value
  bool familiarisation = false;
  DistortionSign sign = DistortionSign::amplify;
  TargetSequence sequence = TargetSequence::chest_air_chest;
  double level_db = 0.0;         // |gamma| presented
  double gain_db = 0.0;          // signed gain presented: sign_factor(sign) * level_db
  std::optional<Answer> answer;  // empty until answered
};

class CalibrationRun {
 public:
  static Result<CalibrationRun> create(const CalibrationRunConfig& config);

  bool finished() const { return !current_.has_value(); }
  // The trial to present now. Precondition: !finished().
  const CalibrationTrial& current() const { return *current_; }
  // Records the answer to current() and picks the next trial. Precondition: !finished().
  void record(Answer answer);

  // Every answered trial in presentation order, familiarisation included (flagged).
  const std::vector<CalibrationTrial>& trials() const { return trials_; }
  const std::vector<StaircaseCondition>& conditions() const { return conditions_; }
  const UpDownStaircase& staircase(std::size_t index) const { return staircases_[index]; }

  // Answered trials of one sign, familiarisation excluded.
  std::vector<LevelAnswer> answers(DistortionSign sign) const;
  // The thesis estimate of a sign: the mean over its staircases of each staircase's
  // estimate_from_reversals(last_k) (a censored one counts with its bound, as the thesis's
  // last level); se = standard deviation across staircases / sqrt(n). Censored when every
  // staircase of the sign is censored on the same side, with the weakest bound (the
  // highest "below", the lowest "above").
  Result<JndEstimate> reversal_estimate(DistortionSign sign, int last_k) const;
  // The maximum-likelihood fit on every answered trial of a sign.
  Result<PsychometricFit> fit(DistortionSign sign, const FitOptions& options) const;

 private:
  explicit CalibrationRun(const CalibrationRunConfig& config);
  void schedule_next();

  CalibrationRunConfig config_;
  SeededRng rng_;
  std::vector<StaircaseCondition> conditions_;
  std::vector<UpDownStaircase> staircases_;
  std::vector<CalibrationTrial> trials_;
  std::optional<CalibrationTrial> current_;
  int familiarisation_done_ = 0;  // familiarisation trials answered
  int last_staircase_ = kFamiliarisationLargeGain;
};

}  // namespace egoreach::calibration
