#pragma once
// The calibration game: the thesis task (SPEC section 4, core/task/thesis_task.h) driving
// the interleaved staircases of calibration::CalibrationRun (SPEC section 5). Each trial
// presents the run's current condition (its target order and signed level), the patient
// reaches T1, T2 and back to T1, then answers the detection question; the answer goes to
// the run. A trial that times out before the question is presented again (the staircase
// never gets an answer the patient did not give). The session ends when every staircase
// has stopped (or at the prescription's trial count). The stimulus levels are the
// staircases': the game never exceeds the safety limit of each sign (the staircases' upper
// bound is set to it) and the session runner clamps them once more.
// Units: seconds, metres, dB (|gamma| for levels and JNDs, signed for gains).

#include <memory>
#include <optional>
#include <span>

#include "egoreach/core/calibration/calibration_run.h"
#include "egoreach/core/task/thesis_task.h"
#include "framework/game.h"

namespace egoreach::games {

class CalibrationGame final : public Game {
 public:
  static constexpr std::string_view kName = "calibration";
  static constexpr std::string_view kDescription =
      "the thesis reaching task driving interleaved JND staircases (detection question after "
      "each trial)";
  static std::span<const ParameterSpec> parameters();

  static Result<std::unique_ptr<Game>> create(const GameSetup& setup);

  std::string_view name() const override { return kName; }
  std::optional<double> stimulus_gain_db() const override;
  bool finished() const override { return run_.finished(); }
  Status start_trial(const TrialStart& start) override;
  TrialPhase update(const GameFrame& frame) override;
  void answer(calibration::Answer answer, double time_s) override;
  const Scene& scene() const override { return scene_; }
  task::TrialRecord end_trial() override;
  // Per calibrated sign: the thesis estimate (mean of the last k reversals per staircase,
  // averaged over staircases) and the maximum-likelihood fit on all its trials, each as
  // <sign>_jnd_<estimator>_db, _se_db and _censoring (calibration::censoring_value: the
  // JND is then a bound).
  std::vector<calibration::NamedValue> summary() const override;

  const calibration::CalibrationRun& run() const { return run_; }

 private:
  CalibrationGame(const GameSetup& setup, calibration::CalibrationRun run, task::ThesisTask task,
                  int jnd_last_k);
  void refresh_scene();

  GameSetup setup_;
  calibration::CalibrationRun run_;
  task::ThesisTask task_;
  int jnd_last_k_;
  Scene scene_;
  int last_shown_ = -1;  // the thesis task's current target index, to detect a new one
};

}  // namespace egoreach::games
