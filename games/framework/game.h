#pragma once
// The interface every game implements on the shared framework. A game owns its trial
// logic (which targets, when a trial succeeds, what it asks); the session runner owns the
// frame loop, the motion pipeline, the gain and the recording. A game decides nothing about
// gains: the runner applies the session's gain policy and the therapist's safety limits;
// only a psychophysical procedure (the calibration game's staircases) proposes a stimulus
// level per trial, which the runner still clamps to the safety limits.
//
// Trial lifecycle, driven by the runner:
//   start_trial()  ->  update() every frame (kPlaying)  ->  [kQuestion: answer()]
//   -> kOver -> end_trial() returns the trial's record.
// Units: seconds (the session clock), metres, dB; frame: world.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/calibration/gain_policy.h"
#include "egoreach/core/result.h"
#include "egoreach/core/task/thesis_targets.h"
#include "egoreach/core/task/trial_record.h"
#include "framework/game_frame.h"
#include "framework/game_parameters.h"
#include "framework/scene.h"

namespace egoreach::games {

// What a game is created with, once per session.
struct GameSetup {
  const BodyModel* body = nullptr;                   // the patient's body model; outlives the game
  task::Handedness hand = task::Handedness::kRight;  // the hand that plays
  GameParameters parameters;                         // resolved against the game's specs
  calibration::SafetyLimits limits;                  // the therapist's, for stimulus ranges
  std::uint64_t seed = 1;
};

struct TrialStart {
  int index = 0;                       // 0-based within the session
  double gain_db = 0.0;                // the gain in force for the whole trial
  double time_s = 0.0;                 // the trial's start on the session clock
  const BodyState* tracked = nullptr;  // the body in this frame's pose
};

enum class TrialPhase { kPlaying, kQuestion, kOver };

class Game {
 public:
  virtual ~Game() = default;
  virtual std::string_view name() const = 0;

  // The stimulus level a procedure needs for the next trial (signed dB); empty when the
  // session's gain policy decides, which is every game but the calibration.
  virtual std::optional<double> stimulus_gain_db() const { return std::nullopt; }
  // True when the game's own procedure is complete (a calibration run that has converged);
  // the session then ends before its prescribed trial count.
  virtual bool finished() const { return false; }

  // Errors are a trial that cannot be set up for this body (e.g. the air target of the
  // thesis task impossible for these proportions): the runner ends the session with it.
  virtual Status start_trial(const TrialStart& start) = 0;
  virtual TrialPhase update(const GameFrame& frame) = 0;
  // The detection question's answer. Precondition: the last update() gave kQuestion.
  virtual void answer(calibration::Answer answer, double time_s) = 0;
  virtual const Scene& scene() const = 0;
  // The finished trial, metrics not yet computed. Precondition: update() gave kOver.
  virtual task::TrialRecord end_trial() = 0;

  // What the session produced beyond its trials (e.g. the JND estimates), for the report.
  virtual std::vector<calibration::NamedValue> summary() const { return {}; }
};

}  // namespace egoreach::games
