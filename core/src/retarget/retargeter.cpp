#include "egoreach/core/retarget/retargeter.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace egoreach {

Retargeter::Retargeter(const Skeleton& source, const BodyModel& source_body, const Skeleton& target,
                       const BodyModel& target_body, const Pose& target_rest,
                       const PipelineSettings& settings)
    : source_(source),
      source_body_(source_body),
      target_(target),
      target_body_(target_body),
      settings_(settings),
      transfer_(source, source_body, target, target_body, target_rest),
      source_global_(source.joint_count()),
      target_global_(target.joint_count()),
      source_state_(source_body) {
  settings_.egocentric.normalise_by_path = true;
  for (auto& coordinates : coordinates_)
    reserve_coordinates(source_body, coordinates);
}

const FrameReport& Retargeter::run(const Pose& source_pose, Pose& target_pose) {
  compute_global_transforms(source_, source_pose, source_global_);
  source_state_.update(source_body_, source_global_);
  const auto transferred = transfer_.transfer(source_state_, target_pose);
  std::copy(transferred.begin(), transferred.end(), target_global_.begin());
  const BodyState& target_state = transfer_.target_state();

  for (int e = 0; e < kEffectorCount; ++e) {
    EffectorReport& report = report_.effectors[e];
    report.distorted = settings_.distorted[e];
    if (!report.distorted)
      continue;
    const Effector effector = kAllEffectors[e];
    const EffectorShape& source_shape = source_body_.effectors[e];
    const EffectorShape& shape = target_body_.effectors[e];
    const LimbChain chain{shape.limb_root, shape.limb_mid, shape.joint};

    encode_effector(source_body_, source_state_, effector, settings_.egocentric, coordinates_[e]);
    const glm::vec3 goal_offset = shape.goal_fraction * target_state.effector_axis_world_m[e];
    const glm::vec3 distorted_end = decode_effector(target_body_, target_state, coordinates_[e],
                                                    settings_.distortion, settings_.egocentric) -
                                    goal_offset;
    glm::vec3 end_goal = distorted_end;
    const LimbLengths lengths = measure_limb(target_global_, chain);
    const glm::vec3 root = target_global_[shape.limb_root].translation_m;
    if (settings_.limit_to_reach) {
      const glm::vec3 undistorted_end =
          settings_.distortion.is_identity()
              ? distorted_end
              : decode_effector(target_body_, target_state, coordinates_[e], Distortion::identity(),
                                settings_.egocentric) -
                    goal_offset;
      ReachGoal goal;
      goal.patient = {source_global_[source_shape.limb_root].translation_m,
                      glm::distance(source_global_[source_shape.limb_root].translation_m,
                                    source_global_[source_shape.limb_mid].translation_m) +
                          glm::distance(source_global_[source_shape.limb_mid].translation_m,
                                        source_global_[source_shape.joint].translation_m)};
      goal.patient_hand_world_m = source_global_[source_shape.joint].translation_m;
      goal.avatar = {root, lengths.upper_m + lengths.lower_m};
      goal.undistorted_goal_world_m = undistorted_end;
      goal.distorted_goal_world_m = distorted_end;
      report.reach_weight = reach_fade_weight(
          settings_.reach, glm::distance(goal.patient_hand_world_m, goal.patient.centre_world_m),
          goal.patient.radius_m);
      end_goal = limit_goal_to_reach(settings_.reach, goal);
    }

    const LimbIkSolution solution =
        meet_limb_goal(target_, chain, solvers_[e], end_goal, target_global_[shape.joint].rotation,
                       target_pose, target_global_);

    report.reached = solution.reached;
    report.miss_distance_m = solution.miss_distance_m;
    report.nearest_gap_m = coordinates_[e].nearest_gap_m;
    report.real_goal_world_m = source_state_.effector_goal_world_m(source_body_, effector);
    report.avatar_goal_world_m = solution.end_pos_m + goal_offset;
  }
  return report_;
}

}  // namespace egoreach
