#pragma once
// The air-target reaching game: each trial shows one target in the air at a prescribed
// fraction of the arm's length from the shoulder (reach_target.h), in one of a fixed set of
// directions drawn at random (seeded); the hand must hold on it for the dwell before the
// time limit, then return to where it started. A trial succeeds when the target was
// reached in time. The reach fraction adapts toward the prescribed success rate
// (adaptive_difficulty.h) between its prescribed bounds.
// Units: seconds, metres, radians.

#include <memory>
#include <span>

#include "egoreach/core/calibration/seeded_rng.h"
#include "framework/game.h"
#include "framework/target_sequence_trial.h"
#include "reaching/adaptive_difficulty.h"
#include "reaching/reach_target.h"

namespace egoreach::games {

class ReachingGame final : public Game {
 public:
  static constexpr std::string_view kName = "reaching";
  static constexpr std::string_view kDescription =
      "reach air targets at prescribed fractions of arm length; difficulty adapts to a target "
      "success rate";
  static std::span<const ParameterSpec> parameters();
  // The directions targets are drawn from.
  static std::span<const ReachDirection> directions();

  static Result<std::unique_ptr<Game>> create(const GameSetup& setup);

  std::string_view name() const override { return kName; }
  Status start_trial(const TrialStart& start) override;
  TrialPhase update(const GameFrame& frame) override { return trial_.update(frame); }
  void answer(calibration::Answer, double) override {}
  const Scene& scene() const override { return trial_.scene(); }
  task::TrialRecord end_trial() override;
  std::vector<calibration::NamedValue> summary() const override;

  // The reach fraction the next trial uses.
  double reach_fraction() const { return difficulty_.level(); }

 private:
  ReachingGame(const GameSetup& setup, const GameParameters& parameters,
               const DifficultyRule& rule);

  GameSetup setup_;
  GameParameters parameters_;
  AdaptiveDifficulty difficulty_;
  calibration::SeededRng rng_;
  TargetSequenceTrial trial_;
  int trials_ = 0;
  int successes_ = 0;
};

}  // namespace egoreach::games
