#include "egoreach/core/pipeline/motion_pipeline.h"

#include <algorithm>
#include <cassert>

#include <glm/geometric.hpp>

namespace egoreach {
namespace {
constexpr float kUnchangedGoalM = 1e-6f;
}  // namespace

MotionPipeline::MotionPipeline(const Skeleton& skeleton, const BodyModel& body,
                               const PipelineSettings& settings)
    : skeleton_(skeleton),
      body_(body),
      settings_(settings),
      state_(body, BodyState::Detail::kSurface),
      tracked_global_(skeleton.joint_count()),
      avatar_global_(skeleton.joint_count()),
      filters_{OneEuroFilter(settings.output_filter.value_or(OneEuroParams{})),
               OneEuroFilter(settings.output_filter.value_or(OneEuroParams{})),
               OneEuroFilter(settings.output_filter.value_or(OneEuroParams{})),
               OneEuroFilter(settings.output_filter.value_or(OneEuroParams{}))},
      speed_limiters_{SpeedLimiter(settings.max_goal_speed_m_per_s.value_or(1.0f)),
                      SpeedLimiter(settings.max_goal_speed_m_per_s.value_or(1.0f)),
                      SpeedLimiter(settings.max_goal_speed_m_per_s.value_or(1.0f)),
                      SpeedLimiter(settings.max_goal_speed_m_per_s.value_or(1.0f))},
      tracking_fade_(settings.tracking_loss_fade_s.value_or(std::pair{0.5, 0.5}).first,
                     settings.tracking_loss_fade_s.value_or(std::pair{0.5, 0.5}).second) {
  // Decoded on the pose that was encoded (goal_displacement_in_encoding_pose): the local
  // parameters another body or pose would need are not computed.
  settings_.egocentric.local_parameters = false;
  for (auto& coordinates : coordinates_)
    reserve_coordinates(body, coordinates);
}

void MotionPipeline::reset() {
  for (auto& solver : solvers_)
    solver = LimbIkSolver();
  for (auto& filter : filters_)
    filter.reset();
  for (auto& limiter : speed_limiters_)
    limiter.reset();
  tracking_fade_.reset();
}

const FrameReport& MotionPipeline::run(const Pose& tracked_pose, double time_s, Pose& avatar_pose,
                                       bool tracking_valid) {
  assert(tracked_pose.joint_count() == skeleton_.joint_count());
  assert(avatar_pose.joint_count() == skeleton_.joint_count());
  compute_global_transforms(skeleton_, tracked_pose, tracked_global_);
  state_.update(body_, tracked_global_);
  std::copy(tracked_pose.local_rotations.begin(), tracked_pose.local_rotations.end(),
            avatar_pose.local_rotations.begin());
  std::copy(tracked_pose.local_translations_m.begin(), tracked_pose.local_translations_m.end(),
            avatar_pose.local_translations_m.begin());
  std::copy(tracked_global_.begin(), tracked_global_.end(), avatar_global_.begin());

  report_.tracking_weight =
      settings_.tracking_loss_fade_s ? tracking_fade_.update(tracking_valid, time_s) : 1.0f;

  for (int e = 0; e < kEffectorCount; ++e) {
    EffectorReport& report = report_.effectors[e];
    report.distorted = settings_.distorted[e];
    if (!report.distorted)
      continue;
    const Effector effector = kAllEffectors[e];
    const EffectorShape& shape = body_.effectors[e];
    const LimbChain chain{shape.limb_root, shape.limb_mid, shape.joint};

    EgocentricCoordinates& coordinates = coordinates_[e];
    encode_effector(body_, state_, effector, settings_.egocentric, coordinates);
    const glm::vec3 goal_offset = shape.goal_fraction * state_.effector_axis_world_m[e];
    const glm::vec3 real_end = tracked_global_[shape.joint].translation_m;
    glm::vec3 end_goal =
        real_end + goal_displacement_in_encoding_pose(coordinates, settings_.distortion);

    const LimbLengths lengths = measure_limb(tracked_global_, chain);
    const glm::vec3 root = tracked_global_[shape.limb_root].translation_m;
    const ReachSphere sphere{root, lengths.upper_m + lengths.lower_m};
    report.reach_weight = 1.0f;
    if (settings_.limit_to_reach) {
      report.reach_weight =
          reach_fade_weight(settings_.reach, glm::distance(real_end, root), sphere.radius_m);
      end_goal = limit_goal_to_reach(settings_.reach, sphere, real_end, end_goal);
    }
    end_goal = real_end + report_.tracking_weight * (end_goal - real_end);
    if (settings_.output_filter)
      end_goal = filters_[e].filter(end_goal, time_s);
    if (settings_.max_goal_speed_m_per_s)
      end_goal = speed_limiters_[e].limit(end_goal, time_s);

    report.real_goal_world_m = real_end + goal_offset;
    if (glm::distance(end_goal, real_end) < kUnchangedGoalM) {
      // The tracked limb already meets its goal (no distortion here): re-solving it would
      // only add float rounding, which near full extension reaches a few tenths of a mm.
      report.reached = true;
      report.miss_distance_m = 0.0f;
      report.nearest_gap_m = coordinates.nearest_gap_m;
      report.avatar_goal_world_m = report.real_goal_world_m;
      continue;
    }

    const LimbIkSolution solution =
        meet_limb_goal(skeleton_, chain, solvers_[e], end_goal,
                       tracked_global_[shape.joint].rotation, avatar_pose, avatar_global_);

    report.reached = solution.reached;
    report.miss_distance_m = solution.miss_distance_m;
    report.nearest_gap_m = coordinates.nearest_gap_m;
    report.avatar_goal_world_m = solution.end_pos_m + goal_offset;
  }
  return report_;
}

}  // namespace egoreach
