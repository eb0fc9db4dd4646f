#include "calibration/calibration_game.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace egoreach::games {
namespace {

using calibration::DistortionSign;
using calibration::TargetSequence;

constexpr std::array<ParameterSpec, 9> kParameters = {{
    {"amplify", 1.0, 0.0, 1.0, "1: calibrate the amplification JND"},
    {"hinder", 1.0, 0.0, 1.0, "1: calibrate the hindrance JND"},
    {"sequences", 4.0, 1.0, 4.0,
     "how many of the target orders chest-air-chest, leg-air-leg, chest-leg-chest, "
     "leg-chest-leg (in that order) get their staircases"},
    {"start_high_db", 9.0, 0.5, 20.0, "the high start level, |gamma| dB (the low one is 0)"},
    {"stop_trials", 20.0, 1.0, 100.0, "trials per staircase at most"},
    {"stop_reversals", 7.0, 1.0, 30.0, "reversals that end a staircase"},
    {"familiarisation_trials", 3.0, 0.0, 10.0, "trials of each familiarisation staircase"},
    {"jnd_last_k", 4.0, 1.0, 30.0, "reversals averaged per staircase for the JND"},
    {"air_distance_fraction", 0.75, 0.3, 1.0, "air target distance, fraction of arm length"},
}};

constexpr std::array<TargetSequence, 4> kOrders = {
    TargetSequence::chest_air_chest, TargetSequence::leg_air_leg, TargetSequence::chest_leg_chest,
    TargetSequence::leg_chest_leg};

}  // namespace

std::span<const ParameterSpec> CalibrationGame::parameters() {
  return kParameters;
}

Result<std::unique_ptr<Game>> CalibrationGame::create(const GameSetup& setup) {
  if (setup.body == nullptr)
    return make_error("calibration: no body model");
  auto resolved = resolve_parameters(kName, kParameters, setup.parameters);
  if (!resolved)
    return Error{resolved.error()};
  const GameParameters& p = resolved.value();
  if (Status s = calibration::validate(setup.limits); !s)
    return Error{"calibration: " + s.error()};

  calibration::CalibrationRunConfig config;
  config.signs.clear();
  double ceiling_db = 0.0;  // the largest level any calibrated sign may present
  if (p.at("amplify") > 0.5) {
    config.signs.push_back(DistortionSign::amplify);
    ceiling_db = std::max(ceiling_db, setup.limits.max_amplification_db);
  }
  if (p.at("hinder") > 0.5) {
    config.signs.push_back(DistortionSign::hinder);
    ceiling_db = std::max(ceiling_db, setup.limits.max_hindrance_db);
  }
  if (config.signs.empty())
    return make_error("calibration: neither 'amplify' nor 'hinder' is prescribed");
  if (!(ceiling_db > 0.0))
    return make_error("calibration: the safety limits allow no distortion to calibrate");
  const auto orders = static_cast<std::size_t>(p.at("sequences"));
  config.sequences.assign(kOrders.begin(), kOrders.begin() + static_cast<long>(orders));
  const double high_db = std::min(p.at("start_high_db"), ceiling_db);
  config.start_levels_db = {0.0, high_db};
  config.staircase = calibration::thesis_staircase_config(0.0);
  config.staircase.max_db = ceiling_db;
  config.staircase.stop_trials = static_cast<int>(p.at("stop_trials"));
  config.staircase.stop_reversals = static_cast<int>(p.at("stop_reversals"));
  config.familiarisation_trials = static_cast<int>(p.at("familiarisation_trials"));
  config.familiarisation_large_gain_db = config.signs.front() == DistortionSign::amplify
                                             ? std::min(9.0, setup.limits.max_amplification_db)
                                             : -std::min(9.0, setup.limits.max_hindrance_db);
  config.seed = setup.seed;
  auto run = calibration::CalibrationRun::create(config);
  if (!run)
    return Error{"calibration: " + run.error()};

  task::ThesisTaskConfig task_config;
  task_config.handedness = setup.hand;
  task_config.air_distance_fraction = static_cast<float>(p.at("air_distance_fraction"));
  task_config.seed = setup.seed ^ 0x9e3779b97f4a7c15ULL;  // its own stream (dwell draws)
  auto thesis = task::ThesisTask::create(*setup.body, task_config);
  if (!thesis)
    return Error{"calibration: " + thesis.error()};
  return std::unique_ptr<Game>(new CalibrationGame(setup, std::move(run).value(),
                                                   std::move(thesis).value(),
                                                   static_cast<int>(p.at("jnd_last_k"))));
}

CalibrationGame::CalibrationGame(const GameSetup& setup, calibration::CalibrationRun run,
                                 task::ThesisTask task, int jnd_last_k)
    : setup_(setup), run_(std::move(run)), task_(std::move(task)), jnd_last_k_(jnd_last_k) {}

std::optional<double> CalibrationGame::stimulus_gain_db() const {
  if (run_.finished())
    return std::nullopt;
  return run_.current().gain_db;
}

Status CalibrationGame::start_trial(const TrialStart& start) {
  if (run_.finished())
    return make_error("calibration: the run is complete");
  const TargetSequence sequence = run_.current().sequence;
  if (Status s = task_.start_trial(sequence, start.gain_db, *start.tracked, start.time_s); !s)
    return Error{std::string("calibration (") + calibration::to_string(sequence) +
                 "): " + s.error()};
  last_shown_ = -1;
  refresh_scene();
  return {};
}

void CalibrationGame::refresh_scene() {
  const auto shown = task_.shown_target();
  scene_.targets.clear();
  scene_.question.clear();
  scene_.active = -1;
  if (task_.phase() == task::TaskPhase::kQuestion)
    scene_.question =
        "Did the movements you saw exactly correspond to the movements you performed?";
  if (!shown)
    return;
  // The thesis task's targets in record order; a new one shown is a new go signal.
  int index = 0;
  for (std::size_t i = 0; i < task_.record().targets.size(); ++i) {
    const task::TargetRecord& t = task_.record().targets[i];
    if (t.shown_s && !t.activated_s)
      index = static_cast<int>(i);
  }
  if (index != last_shown_) {
    last_shown_ = index;
    ++scene_.activation_serial;
  }
  SceneTarget target;
  target.name = task_.record().targets[static_cast<std::size_t>(index)].name;
  target.position_world_m = shown->position_world_m;
  target.radius_m = task_.config().target_radius_m;
  target.on_body = shown->role != task::TargetRole::kAir;
  target.state = shown->held ? TargetState::kHeld : TargetState::kShown;
  scene_.targets.push_back(target);
  scene_.active = 0;
}

TrialPhase CalibrationGame::update(const GameFrame& frame) {
  task::TaskFrame input;
  input.time_s = frame.time_s;
  input.hand = frame.hand;
  input.real_palm_world_m = frame.real_palm_world_m;
  input.displayed_palm_world_m = frame.displayed_palm_world_m;
  input.trunk_world_m = frame.trunk_world_m;
  const task::TaskPhase phase = task_.update(*frame.tracked, input);
  refresh_scene();
  if (phase == task::TaskPhase::kQuestion)
    return TrialPhase::kQuestion;
  if (phase == task::TaskPhase::kDone)
    return TrialPhase::kOver;
  return TrialPhase::kPlaying;
}

void CalibrationGame::answer(calibration::Answer answer, double time_s) {
  task_.answer(answer, time_s);
  run_.record(answer);
  refresh_scene();
}

task::TrialRecord CalibrationGame::end_trial() {
  return task_.take_record();
}

std::vector<calibration::NamedValue> CalibrationGame::summary() const {
  std::vector<calibration::NamedValue> out;
  int familiarisation = 0;
  for (const calibration::CalibrationTrial& t : run_.trials())
    familiarisation += t.familiarisation ? 1 : 0;
  out.push_back({"familiarisation_trials", static_cast<double>(familiarisation), "trials"});
  out.push_back(
      {"staircase_trials", static_cast<double>(run_.trials().size()) - familiarisation, "trials"});
  for (const DistortionSign sign : {DistortionSign::amplify, DistortionSign::hinder}) {
    const std::string prefix = sign == DistortionSign::amplify ? "amplification" : "hindrance";
    if (run_.answers(sign).empty())
      continue;
    const auto add = [&](const std::string& estimator, const calibration::JndEstimate& jnd) {
      out.push_back({prefix + "_jnd_" + estimator + "_db", jnd.jnd_db, "dB"});
      out.push_back({prefix + "_jnd_" + estimator + "_se_db", jnd.se_db, "dB"});
      out.push_back({prefix + "_jnd_" + estimator + "_censoring",
                     calibration::censoring_value(jnd.censoring), "-1 below, 0 none, +1 above"});
    };
    if (auto est = run_.reversal_estimate(sign, jnd_last_k_); est)
      add("reversals", est.value());
    if (auto fit = run_.fit(sign, calibration::FitOptions{}); fit)
      add("fit", fit.value().jnd());
  }
  return out;
}

}  // namespace egoreach::games
