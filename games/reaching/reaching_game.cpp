#include "reaching/reaching_game.h"

#include <array>
#include <numbers>

namespace egoreach::games {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

constexpr std::array<ParameterSpec, 9> kParameters = {{
    {"reach_fraction", 0.6, 0.2, 1.2, "first reach distance, fraction of arm length"},
    {"min_fraction", 0.4, 0.2, 1.2, "easiest reach distance, fraction of arm length"},
    {"max_fraction", 0.95, 0.2, 1.2, "hardest reach distance, fraction of arm length"},
    {"difficulty_step", 0.1, 0.01, 0.5, "adaptation step, fraction of arm length"},
    {"target_success_rate", 0.7, 0.05, 0.95, "success rate the difficulty adapts toward"},
    {"time_limit_s", 3.0, 0.5, 30.0, "time to reach the target after it appears, s"},
    {"return_time_limit_s", 5.0, 0.5, 30.0, "time to return to the start, s"},
    {"target_radius_m", 0.05, 0.01, 0.2, "target radius, m"},
    {"dwell_s", 0.1, 0.0, 2.0, "hold on the target, s"},
}};

constexpr std::array<ReachDirection, 6> kDirections = {{
    {0.0, 0.0},
    {20.0 * kDeg, 0.0},
    {40.0 * kDeg, 0.0},
    {-20.0 * kDeg, 0.0},
    {0.0, 20.0 * kDeg},
    {20.0 * kDeg, 20.0 * kDeg},
}};

}  // namespace

std::span<const ParameterSpec> ReachingGame::parameters() {
  return kParameters;
}

std::span<const ReachDirection> ReachingGame::directions() {
  return kDirections;
}

Result<std::unique_ptr<Game>> ReachingGame::create(const GameSetup& setup) {
  if (setup.body == nullptr)
    return make_error("reaching: no body model");
  auto resolved = resolve_parameters(kName, kParameters, setup.parameters);
  if (!resolved)
    return Error{resolved.error()};
  const GameParameters& p = resolved.value();
  DifficultyRule rule;
  rule.start = p.at("reach_fraction");
  rule.min = p.at("min_fraction");
  rule.max = p.at("max_fraction");
  rule.step = p.at("difficulty_step");
  rule.target_success_rate = p.at("target_success_rate");
  if (Status s = validate(rule); !s)
    return Error{"reaching: " + s.error()};
  return std::unique_ptr<Game>(new ReachingGame(setup, p, rule));
}

ReachingGame::ReachingGame(const GameSetup& setup, const GameParameters& parameters,
                           const DifficultyRule& rule)
    : setup_(setup),
      parameters_(parameters),
      difficulty_(rule),
      rng_(setup.seed),
      trial_(*setup.body) {}

Status ReachingGame::start_trial(const TrialStart& start) {
  const BodyModel& body = *setup_.body;
  const BodyState& state = *start.tracked;
  const ReachDirection direction = kDirections[rng_.index(kDirections.size())];
  const float radius = static_cast<float>(parameters_.at("target_radius_m"));
  const glm::vec3 target =
      reach_target_world_m(body, state, setup_.hand, difficulty_.level(), direction);
  const glm::vec3 palm = state.effector_goal_world_m(body, task::reaching_hand(setup_.hand));

  SequenceTarget reach{task::air_target("air", target, radius), task::TargetRole::kAir,
                       parameters_.at("dwell_s"), parameters_.at("time_limit_s")};
  SequenceTarget home{task::air_target("start", palm, radius), task::TargetRole::kAir,
                      parameters_.at("dwell_s"), parameters_.at("return_time_limit_s")};
  const double timeout_s = reach.time_limit_s + home.time_limit_s + 1.0;
  trial_.start({reach, home}, start, palm, setup_.hand, timeout_s);
  return {};
}

task::TrialRecord ReachingGame::end_trial() {
  // Success is the reach itself; the return only brings the hand back for the next trial.
  const bool reached = trial_.activated(0);
  task::TrialRecord record = trial_.take_record();
  record.success = reached;
  difficulty_.record(reached);
  ++trials_;
  successes_ += reached ? 1 : 0;
  return record;
}

std::vector<calibration::NamedValue> ReachingGame::summary() const {
  return {
      {"success_rate", trials_ > 0 ? static_cast<double>(successes_) / trials_ : 0.0, "fraction"},
      {"final_reach_fraction", difficulty_.level(), "fraction of arm length"}};
}

}  // namespace egoreach::games
