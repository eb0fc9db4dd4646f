#include "egoreach/core/simulation/simulated_patient.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtx/quaternion.hpp>

namespace egoreach::simulation {
namespace {

double minimum_jerk(double tau) {
  const double u = std::clamp(tau, 0.0, 1.0);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

bool on_side(Effector hand, AffectedSide side) {
  return (hand == Effector::kRightHand && side == AffectedSide::kRight) ||
         (hand == Effector::kLeftHand && side == AffectedSide::kLeft);
}

}  // namespace

SimulatedPatient::SimulatedPatient(const PatientProfile& profile)
    : profile_(profile),
      rng_(profile.seed),
      amplification_observer_(profile.amplification_detection, profile.criterion_bias_db,
                              rng_.next_seed()),
      hindrance_observer_(profile.hindrance_detection, profile.criterion_bias_db,
                          rng_.next_seed()) {}

Result<SimulatedPatient> SimulatedPatient::replay(const BvhMotion& motion,
                                                  const PatientProfile& profile) {
  if (Status s = validate(profile); !s)
    return Error{s.error()};
  if (Status s = check_bvh_motion(motion); !s)
    return Error{s.error()};
  if (motion.frame_count < 1)
    return make_error("simulated patient: the motion to replay has no frames");
  SimulatedPatient patient(profile);
  patient.motion_ = &motion;
  patient.skeleton_ = &motion.skeleton;
  return patient;
}

Result<SimulatedPatient> SimulatedPatient::synthetic(const Skeleton& skeleton,
                                                     const Pose& seated_pose, const BodyModel& body,
                                                     const PatientProfile& profile) {
  if (Status s = validate(profile); !s)
    return Error{s.error()};
  if (seated_pose.joint_count() != skeleton.joint_count())
    return make_error("simulated patient: the seated pose does not fit the skeleton");
  SimulatedPatient p(profile);
  p.skeleton_ = &skeleton;
  p.seated_pose_ = seated_pose;
  p.global_.resize(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, seated_pose, p.global_);

  const Effector hand = p.hand();
  const EffectorShape& shape = body.effector(hand);
  p.chain_ = {shape.limb_root, shape.limb_mid, shape.joint};
  const JointIndex spine = body.humanoid[HumanoidJoint::kSpine];
  if (spine == kNoJoint || skeleton.parent(spine) == kNoJoint)
    return make_error("simulated patient: the skeleton has no Spine below the Hips");
  p.lean_joint_ = spine;

  const auto& g = p.global_;
  const glm::vec3 across = g[body.humanoid[HumanoidJoint::kRightUpperArm]].translation_m -
                           g[body.humanoid[HumanoidJoint::kLeftUpperArm]].translation_m;
  // Leaning forward turns the trunk about the patient's left axis (right-handed rotation
  // takes up towards forward), expressed in the lean joint's parent frame.
  const glm::vec3 left_axis = -glm::normalize(across);
  p.lean_axis_parent_ = glm::conjugate(g[skeleton.parent(spine)].rotation) * left_axis;

  // The hand keeps its pose relative to the forearm, so the palm centre is a fixed point of
  // the forearm: the IK's lower segment is elbow -> palm.
  const glm::vec3 elbow = g[shape.limb_mid].translation_m;
  const glm::vec3 wrist = g[shape.joint].translation_m;
  const glm::vec3 palm =
      wrist + g[shape.joint].rotation * (shape.goal_fraction * shape.axis_joint_m);
  p.hand_rotation_world_ = g[shape.joint].rotation;
  p.rest_elbow_to_wrist_m_ = wrist - elbow;
  p.rest_elbow_to_palm_m_ = palm - elbow;
  p.upper_m_ = glm::distance(g[shape.limb_root].translation_m, elbow);
  p.lower_m_ = glm::length(p.rest_elbow_to_palm_m_);
  p.rest_shoulder_world_m_ = g[shape.limb_root].translation_m;
  p.arm_length_m_ = p.upper_m_ + p.lower_m_;
  p.reach_limit_m_ = p.hand_is_affected()
                         ? static_cast<float>(profile.affected_range_fraction) * p.arm_length_m_
                         : p.arm_length_m_;
  p.trunk_height_m_ =
      std::max(glm::distance(p.rest_shoulder_world_m_, g[spine].translation_m), 0.05f);
  p.base_palm_world_m_ = palm;
  // The natural swivel: elbow down and slightly out, away from the trunk.
  const glm::vec3 outward =
      hand == Effector::kRightHand ? glm::normalize(across) : -glm::normalize(across);
  p.elbow_direction_world_ = glm::normalize(glm::vec3(0.0f, -1.0f, 0.0f) + 0.4f * outward);
  p.solver_ = LimbIkSolver(p.elbow_direction_world_);
  return p;
}

Effector SimulatedPatient::hand() const {
  return task::reaching_hand(profile_.handedness);
}

bool SimulatedPatient::hand_is_affected() const {
  return on_side(hand(), profile_.affected);
}

double SimulatedPatient::gaussian() {
  // Box-Muller; 1 - u keeps the logarithm finite.
  const double u1 = 1.0 - rng_.uniform01();
  const double u2 = rng_.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void SimulatedPatient::fold_finished(double time_s) {
  int kept = 0;
  for (int i = 0; i < submovement_count_; ++i) {
    const Submovement& m = submovements_[static_cast<std::size_t>(i)];
    if (time_s >= m.start_s + m.duration_s)
      base_palm_world_m_ += m.displacement_m;
    else
      submovements_[static_cast<std::size_t>(kept++)] = m;
  }
  submovement_count_ = kept;
}

glm::vec3 SimulatedPatient::planned_palm_world_m(double time_s) const {
  glm::vec3 palm = base_palm_world_m_;
  for (int i = 0; i < submovement_count_; ++i) {
    const Submovement& m = submovements_[static_cast<std::size_t>(i)];
    palm +=
        static_cast<float>(minimum_jerk((time_s - m.start_s) / m.duration_s)) * m.displacement_m;
  }
  return palm;
}

double SimulatedPatient::lean_at(double time_s) const {
  return lean_from_rad_ + (lean_to_rad_ - lean_from_rad_) *
                              minimum_jerk((time_s - lean_start_s_) / lean_duration_s_);
}

bool SimulatedPatient::moving(double time_s) const {
  if (is_replay())
    return time_s < motion_->frame_time_s * motion_->frame_count;
  for (int i = 0; i < submovement_count_; ++i) {
    const Submovement& m = submovements_[static_cast<std::size_t>(i)];
    if (time_s < m.start_s + m.duration_s)
      return true;
  }
  return time_s < lean_start_s_ + lean_duration_s_ && lean_from_rad_ != lean_to_rad_;
}

Status SimulatedPatient::reach_to(glm::vec3 target_world_m, double time_s) {
  if (is_replay())
    return make_error("simulated patient: a replayed recording cannot be told where to reach");
  fold_finished(time_s);
  if (submovement_count_ + 2 > kMaxSubmovements)
    return make_error("simulated patient: too many submovements in progress");
  const bool affected = hand_is_affected();
  const double reaction =
      profile_.reaction_time_s * (affected ? profile_.affected_reaction_factor : 1.0) +
      rng_.uniform(-profile_.reaction_jitter_s, profile_.reaction_jitter_s);
  const double start = time_s + reaction;

  glm::vec3 planned_end = base_palm_world_m_;
  for (int i = 0; i < submovement_count_; ++i)
    planned_end += submovements_[static_cast<std::size_t>(i)].displacement_m;
  const double noise = profile_.endpoint_noise_m * (affected ? 2.0 : 1.0);
  const glm::vec3 aim = target_world_m + glm::vec3(static_cast<float>(noise * gaussian()),
                                                   static_cast<float>(noise * gaussian()),
                                                   static_cast<float>(noise * gaussian()));
  const glm::vec3 total = aim - planned_end;
  const double distance = glm::length(total);
  const double speed = affected ? profile_.affected_speed_factor : 1.0;
  const double duration =
      (profile_.movement_time_base_s + profile_.movement_time_per_m_s * distance) / speed;
  const double primary = rng_.uniform(profile_.primary_fraction_min, profile_.primary_fraction_max);
  submovements_[static_cast<std::size_t>(submovement_count_++)] = {
      start, duration, static_cast<float>(primary) * total};
  if (primary < 1.0) {
    const double correction_start = start + rng_.uniform(0.6, 0.8) * duration;
    submovements_[static_cast<std::size_t>(submovement_count_++)] = {
        correction_start, std::max(0.5 * duration, 0.2), static_cast<float>(1.0 - primary) * total};
  }

  // Trunk compensation: lean forward by the angle that brings the shoulder (at trunk height
  // above the lean joint) the missing distance closer, when the target is beyond the reach.
  const double beyond = glm::distance(target_world_m, rest_shoulder_world_m_) - reach_limit_m_;
  const double lean = beyond > 0.0 ? std::min(profile_.max_trunk_lean_rad,
                                              std::asin(std::min(1.0, beyond / trunk_height_m_)))
                                   : 0.0;
  lean_from_rad_ = lean_at(start);
  lean_to_rad_ = lean;
  lean_start_s_ = start;
  lean_duration_s_ = duration;
  return {};
}

Status SimulatedPatient::correct_by(glm::vec3 displacement_m, double time_s) {
  if (is_replay())
    return make_error("simulated patient: a replayed recording cannot be corrected");
  fold_finished(time_s);
  if (submovement_count_ + 1 > kMaxSubmovements)
    return make_error("simulated patient: too many submovements in progress");
  const double duration = (profile_.movement_time_base_s +
                           profile_.movement_time_per_m_s * glm::length(displacement_m)) /
                          (hand_is_affected() ? profile_.affected_speed_factor : 1.0);
  submovements_[static_cast<std::size_t>(submovement_count_++)] = {time_s, duration,
                                                                   displacement_m};
  return {};
}

void SimulatedPatient::pose_at(double time_s, Pose& pose) {
  if (is_replay()) {
    const double frame = std::floor(time_s / motion_->frame_time_s + 0.5);
    const int index =
        static_cast<int>(std::clamp(frame, 0.0, static_cast<double>(motion_->frame_count - 1)));
    motion_->pose_at(index, pose);
    return;
  }
  std::copy(seated_pose_.local_rotations.begin(), seated_pose_.local_rotations.end(),
            pose.local_rotations.begin());
  std::copy(seated_pose_.local_translations_m.begin(), seated_pose_.local_translations_m.end(),
            pose.local_translations_m.begin());
  const float lean = static_cast<float>(lean_at(time_s));
  pose.local_rotations[lean_joint_] =
      glm::angleAxis(lean, lean_axis_parent_) * seated_pose_.local_rotations[lean_joint_];
  compute_global_transforms(*skeleton_, pose, global_);

  glm::vec3 palm = planned_palm_world_m(time_s);
  if (profile_.tracking_noise_m > 0.0) {
    const double n = profile_.tracking_noise_m;
    palm += glm::vec3(static_cast<float>(n * gaussian()), static_cast<float>(n * gaussian()),
                      static_cast<float>(n * gaussian()));
  }
  const glm::vec3 shoulder = global_[chain_.root].translation_m;
  // The (reduced) reach: the palm cannot go farther from the shoulder than the limit.
  const glm::vec3 reach = palm - shoulder;
  const float reach_m = glm::length(reach);
  if (reach_m > reach_limit_m_)
    palm = shoulder + reach * (reach_limit_m_ / reach_m);

  LimbIkGoal goal;
  goal.root_pos_m = shoulder;
  goal.upper_length_m = upper_m_;
  goal.lower_length_m = lower_m_;
  goal.goal_pos_m = palm;
  goal.swivel_hint_pos_m = shoulder + upper_m_ * elbow_direction_world_;
  LimbIkSolution solution = solver_.solve(goal);
  // Turn the forearm (with the hand) by the rotation that takes the rest elbow -> palm
  // vector onto the solved one; the wrist and the hand's orientation follow it exactly.
  const glm::quat turn = glm::rotation(glm::normalize(rest_elbow_to_palm_m_),
                                       glm::normalize(solution.end_pos_m - solution.mid_pos_m));
  solution.end_pos_m = solution.mid_pos_m + turn * rest_elbow_to_wrist_m_;
  apply_limb_solution(*skeleton_, chain_, solution, turn * hand_rotation_world_, pose, global_);
}

double SimulatedPatient::probability_no(double gain_db) const {
  return gain_db >= 0.0 ? amplification_observer_.probability_no(gain_db)
                        : hindrance_observer_.probability_no(-gain_db);
}

calibration::Answer SimulatedPatient::answer_detection(double gain_db) {
  return gain_db >= 0.0 ? amplification_observer_.respond(gain_db)
                        : hindrance_observer_.respond(-gain_db);
}

}  // namespace egoreach::simulation
