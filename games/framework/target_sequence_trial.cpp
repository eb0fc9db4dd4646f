#include "framework/target_sequence_trial.h"

#include <cassert>

namespace egoreach::games {

void TargetSequenceTrial::start(std::vector<SequenceTarget> targets, const TrialStart& start,
                                glm::vec3 start_palm_world_m, task::Handedness hand,
                                double timeout_s) {
  assert(!targets.empty() && timeout_s > 0.0);
  targets_ = std::move(targets);
  timeout_s_ = timeout_s;
  over_ = false;
  record_ = task::TrialRecord{};
  record_.handedness = hand;
  record_.gain_db = start.gain_db;
  record_.start_s = start.time_s;
  task::TargetRecord origin;
  origin.role = task::TargetRole::kAir;
  origin.name = "start";
  origin.position_world_m = start_palm_world_m;
  origin.shown_s = origin.contact_s = origin.activated_s = start.time_s;
  record_.targets.push_back(origin);
  scene_.targets.clear();
  for (const SequenceTarget& t : targets_) {
    task::TargetRecord r;
    r.role = t.role;
    r.name = t.target.name;
    record_.targets.push_back(r);
    SceneTarget shown;
    shown.name = t.target.name;
    shown.radius_m = t.target.radius_m;
    shown.on_body = t.target.placement != task::TargetPlacement::kAir;
    scene_.targets.push_back(shown);
  }
  scene_.question.clear();
  show(0, *start.tracked, start.time_s);
}

void TargetSequenceTrial::show(std::size_t index, const BodyState& state, double time_s) {
  current_ = index;
  dwell_.reset(targets_[index].dwell_s);
  task::TargetRecord& r = record_.targets[index + 1];
  r.shown_s = time_s;
  r.position_world_m = task::target_position_world_m(*body_, state, targets_[index].target);
  scene_.targets[index].position_world_m = r.position_world_m;
  scene_.targets[index].state = TargetState::kShown;
  scene_.active = static_cast<int>(index);
  ++scene_.activation_serial;
}

TrialPhase TargetSequenceTrial::update(const GameFrame& frame) {
  if (over_)
    return TrialPhase::kOver;
  const auto to_d = [](glm::vec3 p) { return glm::dvec3(p); };
  record_.real_hand.push_back({frame.time_s, to_d(frame.real_palm_world_m)});
  record_.displayed_hand.push_back({frame.time_s, to_d(frame.displayed_palm_world_m)});
  record_.trunk.push_back({frame.time_s, to_d(frame.trunk_world_m)});

  const SequenceTarget& target = targets_[current_];
  task::TargetRecord& r = record_.targets[current_ + 1];
  SceneTarget& shown = scene_.targets[current_];
  // Skin targets move with the (real) body, which the displayed trunk follows exactly.
  shown.position_world_m = task::target_position_world_m(*body_, *frame.tracked, target.target);
  const bool on =
      task::hand_on_target(frame.hand, target.target, shown.position_world_m, contact_gap_m_);
  const bool done = dwell_.update(on, frame.time_s);
  shown.state = dwell_.held_since_s() ? TargetState::kHeld : TargetState::kShown;
  bool advance = false;
  if (done) {
    r.contact_s = dwell_.held_since_s();
    r.activated_s = frame.time_s;
    r.position_world_m = shown.position_world_m;
    shown.state = TargetState::kActivated;
    advance = true;
  } else if (frame.time_s - *r.shown_s > target.time_limit_s) {
    r.position_world_m = shown.position_world_m;
    shown.state = TargetState::kHidden;  // missed
    advance = true;
  }
  if (frame.time_s - record_.start_s > timeout_s_) {
    record_.timed_out = true;
    advance = false;
    over_ = true;
  }
  if (advance) {
    if (current_ + 1 < targets_.size()) {
      show(current_ + 1, *frame.tracked, frame.time_s);
    } else {
      over_ = true;
    }
  }
  if (over_) {
    scene_.active = -1;
    bool all = !record_.timed_out;
    for (std::size_t i = 0; i < targets_.size(); ++i)
      all = all && activated(i);
    record_.success = all;
    return TrialPhase::kOver;
  }
  return TrialPhase::kPlaying;
}

bool TargetSequenceTrial::activated(std::size_t sequence_index) const {
  return record_.targets[sequence_index + 1].activated_s.has_value();
}

task::TrialRecord TargetSequenceTrial::take_record() {
  task::TrialRecord out = std::move(record_);
  record_ = task::TrialRecord{};
  return out;
}

}  // namespace egoreach::games
