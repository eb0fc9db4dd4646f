#include "self_touch/self_touch_game.h"

#include <utility>

namespace egoreach::games {
namespace {

constexpr std::array<ParameterSpec, 4> kParameters = {{
    {"time_limit_s", 4.0, 0.5, 30.0, "time to touch the spot after it lights up, s"},
    {"return_time_limit_s", 5.0, 0.5, 30.0, "time to return to the start, s"},
    {"dwell_s", 0.2, 0.0, 2.0, "hold on the spot, s"},
    {"target_radius_m", 0.06, 0.01, 0.2, "spot radius, m"},
}};

}  // namespace

const char* to_string(BodySpot spot) {
  switch (spot) {
    case BodySpot::kShoulder:
      return "shoulder";
    case BodySpot::kThigh:
      return "thigh";
    case BodySpot::kChest:
      return "chest";
    case BodySpot::kHead:
      break;
  }
  return "head";
}

Result<SequenceTarget> body_spot_target(const BodyModel& body, task::Handedness hand, BodySpot spot,
                                        float radius_m) {
  const bool right = hand == task::Handedness::kRight;
  Result<task::Target> target = make_error("self-touch: unknown spot");
  task::TargetRole role = task::TargetRole::kChest;
  switch (spot) {
    case BodySpot::kShoulder:
      // The front of the other upper arm near its top: the hand crosses the body.
      target = task::capsule_target(body, right ? "LeftUpperArm" : "RightUpperArm", 0.15f,
                                    {0.0f, 0.0f, 1.0f}, radius_m);
      break;
    case BodySpot::kThigh:
      target = task::capsule_target(body, right ? "RightUpperLeg" : "LeftUpperLeg", 0.5f,
                                    {0.0f, 0.0f, 1.0f}, radius_m);
      role = task::TargetRole::kLeg;
      break;
    case BodySpot::kChest:
      target = task::landmark_target(body, right ? "chestLeft" : "chestRight", radius_m);
      break;
    case BodySpot::kHead:
      target = task::landmark_target(body, "foreHead", radius_m);
      break;
  }
  if (!target)
    return Error{"self-touch (" + std::string(to_string(spot)) + "): " + target.error()};
  SequenceTarget out;
  out.target = std::move(target).value();
  out.target.name = to_string(spot);
  out.role = role;
  return out;
}

std::span<const ParameterSpec> SelfTouchGame::parameters() {
  return kParameters;
}

Result<std::unique_ptr<Game>> SelfTouchGame::create(const GameSetup& setup) {
  if (setup.body == nullptr)
    return make_error("self-touch: no body model");
  auto resolved = resolve_parameters(kName, kParameters, setup.parameters);
  if (!resolved)
    return Error{resolved.error()};
  const GameParameters& p = resolved.value();
  std::array<SequenceTarget, kBodySpotCount> spots;
  for (int i = 0; i < kBodySpotCount; ++i) {
    auto spot = body_spot_target(*setup.body, setup.hand, static_cast<BodySpot>(i),
                                 static_cast<float>(p.at("target_radius_m")));
    if (!spot)
      return Error{spot.error()};
    spots[static_cast<std::size_t>(i)] = std::move(spot).value();
    spots[static_cast<std::size_t>(i)].dwell_s = p.at("dwell_s");
    spots[static_cast<std::size_t>(i)].time_limit_s = p.at("time_limit_s");
  }
  return std::unique_ptr<Game>(new SelfTouchGame(setup, p, std::move(spots)));
}

SelfTouchGame::SelfTouchGame(const GameSetup& setup, const GameParameters& parameters,
                             std::array<SequenceTarget, kBodySpotCount> spots)
    : setup_(setup),
      parameters_(parameters),
      spots_(std::move(spots)),
      rng_(setup.seed),
      trial_(*setup.body) {
  for (int i = 0; i < kBodySpotCount; ++i)
    order_[static_cast<std::size_t>(i)] = static_cast<BodySpot>(i);
}

void SelfTouchGame::shuffle_block() {
  // Fisher-Yates with the seeded source: every spot once per block of four trials.
  for (std::size_t i = order_.size() - 1; i > 0; --i)
    std::swap(order_[i], order_[rng_.index(i + 1)]);
}

Status SelfTouchGame::start_trial(const TrialStart& start) {
  if (++position_ == kBodySpotCount) {
    position_ = 0;
    shuffle_block();
  }
  const BodyModel& body = *setup_.body;
  const glm::vec3 palm =
      start.tracked->effector_goal_world_m(body, task::reaching_hand(setup_.hand));
  const SequenceTarget& spot = spots_[static_cast<std::size_t>(this->spot())];
  SequenceTarget home{task::air_target("start", palm, spot.target.radius_m), task::TargetRole::kAir,
                      0.1, parameters_.at("return_time_limit_s")};
  ++shown_[static_cast<std::size_t>(this->spot())];
  trial_.start({spot, home}, start, palm, setup_.hand, spot.time_limit_s + home.time_limit_s + 1.0);
  return {};
}

task::TrialRecord SelfTouchGame::end_trial() {
  const bool touched = trial_.activated(0);
  task::TrialRecord record = trial_.take_record();
  record.success = touched;
  touched_[static_cast<std::size_t>(spot())] += touched ? 1 : 0;
  return record;
}

std::vector<calibration::NamedValue> SelfTouchGame::summary() const {
  std::vector<calibration::NamedValue> out;
  for (int i = 0; i < kBodySpotCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.push_back({std::string(to_string(static_cast<BodySpot>(i))) + "_touched",
                   static_cast<double>(touched_[k]), "trials"});
    out.push_back({std::string(to_string(static_cast<BodySpot>(i))) + "_shown",
                   static_cast<double>(shown_[k]), "trials"});
  }
  return out;
}

}  // namespace egoreach::games
