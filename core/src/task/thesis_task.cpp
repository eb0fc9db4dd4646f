#include "egoreach/core/task/thesis_task.h"

#include <cmath>

#include "egoreach/core/task/air_target.h"

namespace egoreach::task {
namespace {

using calibration::TargetSequence;

struct Roles {
  TargetRole t1, t2, t3;  // t3: the unused skin target (air sequences only)
};

Roles roles_of(TargetSequence sequence) {
  switch (sequence) {
    case TargetSequence::chest_air_chest:
      return {TargetRole::kChest, TargetRole::kAir, TargetRole::kLeg};
    case TargetSequence::leg_air_leg:
      return {TargetRole::kLeg, TargetRole::kAir, TargetRole::kChest};
    case TargetSequence::chest_leg_chest:
      return {TargetRole::kChest, TargetRole::kLeg, TargetRole::kLeg};
    case TargetSequence::leg_chest_leg:
      break;
  }
  return {TargetRole::kLeg, TargetRole::kChest, TargetRole::kChest};
}

bool finite_non_negative(double value) {
  return std::isfinite(value) && value >= 0.0;
}

}  // namespace

Status validate(const ThesisTaskConfig& c) {
  if (!finite_non_negative(c.t1_dwell_min_s) || !finite_non_negative(c.t1_dwell_max_s) ||
      c.t1_dwell_max_s < c.t1_dwell_min_s)
    return make_error(
        "thesis task: t1_dwell_min_s and t1_dwell_max_s must be finite, >= 0, "
        "min <= max");
  if (!finite_non_negative(c.next_dwell_s))
    return make_error("thesis task: next_dwell_s must be finite and >= 0");
  if (!(std::isfinite(c.timeout_s) && c.timeout_s > 0.0))
    return make_error("thesis task: timeout_s must be finite and positive");
  if (!(c.air_distance_fraction > 0.0f && c.air_distance_fraction <= 1.0f))
    return make_error("thesis task: air_distance_fraction must be in (0, 1]");
  if (!(c.target_radius_m > 0.0f) || !std::isfinite(c.contact_gap_m))
    return make_error("thesis task: target_radius_m must be positive, contact_gap_m finite");
  return {};
}

const char* to_string(TaskPhase phase) {
  switch (phase) {
    case TaskPhase::kIdle:
      return "idle";
    case TaskPhase::kTouchT1:
      return "touch-t1";
    case TaskPhase::kReachT2:
      return "reach-t2";
    case TaskPhase::kReturnT1:
      return "return-t1";
    case TaskPhase::kQuestion:
      return "question";
    case TaskPhase::kDone:
      break;
  }
  return "done";
}

Result<ThesisTask> ThesisTask::create(const BodyModel& body, const ThesisTaskConfig& config) {
  if (Status status = validate(config); !status)
    return Error{status.error()};
  auto targets = thesis_targets(body, config.handedness, config.target_radius_m);
  if (!targets)
    return Error{targets.error()};
  return ThesisTask(body, config, std::move(targets).value());
}

ThesisTask::ThesisTask(const BodyModel& body, const ThesisTaskConfig& config, ThesisTargets targets)
    : body_(&body),
      config_(config),
      targets_(std::move(targets)),
      air_(air_target("air", glm::vec3(0.0f), config.target_radius_m)),
      rng_(config.seed) {}

const Target& ThesisTask::target_of(TargetRole role) const {
  switch (role) {
    case TargetRole::kChest:
      return targets_.chest;
    case TargetRole::kLeg:
      return targets_.leg;
    case TargetRole::kAir:
      break;
  }
  return air_;
}

glm::vec3 ThesisTask::position_of(TargetRole role, const BodyState& state) const {
  return target_position_world_m(*body_, state, target_of(role));
}

Status ThesisTask::start_trial(TargetSequence sequence, double gain_db, const BodyState& state,
                               double time_s) {
  if (phase_ != TaskPhase::kIdle && phase_ != TaskPhase::kDone)
    return make_error("thesis task: a trial is already running");
  const Roles roles = roles_of(sequence);
  if (roles.t2 == TargetRole::kAir) {
    const float d = config_.air_distance_fraction *
                    arm_length_m(*body_, state, reaching_hand(config_.handedness));
    auto air = air_target_position(position_of(roles.t1, state), position_of(roles.t3, state), d);
    if (!air)
      return Error{air.error()};
    air_.air_pos_world_m = air.value();
  }
  record_ = TrialRecord{};
  record_.sequence = sequence;
  record_.handedness = config_.handedness;
  record_.gain_db = gain_db;
  record_.start_s = time_s;
  record_.t1_dwell_s = rng_.uniform(config_.t1_dwell_min_s, config_.t1_dwell_max_s);
  for (TargetRole role : {roles.t1, roles.t2, roles.t1}) {
    TargetRecord target;
    target.role = role;
    target.name = target_of(role).name;
    record_.targets.push_back(target);
  }
  phase_ = TaskPhase::kTouchT1;
  dwell_.reset(record_.t1_dwell_s);
  show(0, state, time_s);
  return {};
}

void ThesisTask::show(int target_index, const BodyState& state, double time_s) {
  current_ = target_index;
  TargetRecord& target = record_.targets[static_cast<std::size_t>(target_index)];
  current_pos_world_m_ = position_of(target.role, state);
  target.position_world_m = current_pos_world_m_;
  target.shown_s = time_s;
}

TaskPhase ThesisTask::update(const BodyState& state, const TaskFrame& frame) {
  if (phase_ != TaskPhase::kTouchT1 && phase_ != TaskPhase::kReachT2 &&
      phase_ != TaskPhase::kReturnT1)
    return phase_;
  const auto to_d = [](glm::vec3 p) { return glm::dvec3(p); };
  record_.real_hand.push_back({frame.time_s, to_d(frame.real_palm_world_m)});
  record_.displayed_hand.push_back({frame.time_s, to_d(frame.displayed_palm_world_m)});
  record_.trunk.push_back({frame.time_s, to_d(frame.trunk_world_m)});
  if (frame.time_s - record_.start_s > config_.timeout_s) {
    record_.timed_out = true;
    record_.success = false;
    phase_ = TaskPhase::kDone;
    return phase_;
  }
  TargetRecord& target = record_.targets[static_cast<std::size_t>(current_)];
  current_pos_world_m_ = position_of(target.role, state);
  const bool on = hand_on_target(frame.hand, target_of(target.role), current_pos_world_m_,
                                 config_.contact_gap_m);
  if (!dwell_.update(on, frame.time_s))
    return phase_;
  target.contact_s = dwell_.held_since_s();
  target.activated_s = frame.time_s;
  target.position_world_m = current_pos_world_m_;
  if (phase_ == TaskPhase::kReturnT1) {
    phase_ = TaskPhase::kQuestion;
    record_.success = true;
    record_.question_s = frame.time_s;
    return phase_;
  }
  phase_ = phase_ == TaskPhase::kTouchT1 ? TaskPhase::kReachT2 : TaskPhase::kReturnT1;
  dwell_.reset(config_.next_dwell_s);
  show(current_ + 1, state, frame.time_s);
  return phase_;
}

void ThesisTask::answer(calibration::Answer answer, double time_s) {
  record_.answer = answer;
  record_.answered_s = time_s;
  phase_ = TaskPhase::kDone;
}

std::optional<ShownTarget> ThesisTask::shown_target() const {
  if (phase_ != TaskPhase::kTouchT1 && phase_ != TaskPhase::kReachT2 &&
      phase_ != TaskPhase::kReturnT1)
    return std::nullopt;
  return ShownTarget{record_.targets[static_cast<std::size_t>(current_)].role, current_pos_world_m_,
                     dwell_.held_since_s().has_value()};
}

TrialRecord ThesisTask::take_record() {
  TrialRecord out = std::move(record_);
  record_ = TrialRecord{};
  return out;
}

}  // namespace egoreach::task
