#pragma once
// The per-frame motion pipeline (SPEC section 3): the patient's tracked pose in, the
// avatar's pose out. For every distorted effector: encode its goal egocentrically on the
// tracked body, decode it with the distortion, fade and clamp it to the reachable sphere,
// optionally filter it, and meet it with the analytic limb IK. Joints of undistorted limbs
// are copied; only local rotations of the distorted limbs change, so bone lengths never do.
//
// The avatar is the patient's own skeleton and body (retarget.h decodes on another one).
// Sized once at construction; run() allocates nothing. Units: metres, seconds.

#include <array>
#include <optional>
#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/distortion/distortion.h"
#include "egoreach/core/distortion/reach_limit.h"
#include "egoreach/core/egocentric/egocentric_coordinates.h"
#include "egoreach/core/filter/one_euro_filter.h"
#include "egoreach/core/filter/speed_limiter.h"
#include "egoreach/core/filter/tracking_loss_fade.h"
#include "egoreach/core/ik/limb_ik.h"
#include "egoreach/core/ik/limb_pose.h"
#include "egoreach/core/skeleton/pose.h"

namespace egoreach {

struct PipelineSettings {
  Distortion distortion = Distortion::identity();
  std::array<bool, kEffectorCount> distorted = {true, true, false, false};  // both hands
  EgocentricParams egocentric;
  bool limit_to_reach = true;
  ReachLimit reach;
  // Temporal behaviour, off by default (batch processing must not smooth the data).
  std::optional<OneEuroParams> output_filter;
  std::optional<float> max_goal_speed_m_per_s;
  std::optional<std::pair<double, double>> tracking_loss_fade_s;  // fade out, fade in
};

struct EffectorReport {
  bool distorted = false;
  bool reached = true;  // false: the limb was extended towards an unreachable goal
  float miss_distance_m = 0.0f;
  float nearest_gap_m = 0.0f;  // the real effector's gap to the body (self-contact < ~1 cm)
  float reach_weight = 1.0f;   // the reachable-sphere fade applied
  glm::vec3 real_goal_world_m{0.0f};
  glm::vec3 avatar_goal_world_m{0.0f};
};

struct FrameReport {
  std::array<EffectorReport, kEffectorCount> effectors;
  float tracking_weight = 1.0f;
};

class MotionPipeline {
 public:
  // `skeleton` and `body` must outlive the pipeline.
  MotionPipeline(const Skeleton& skeleton, const BodyModel& body, const PipelineSettings& settings);

  // One frame. `tracked_pose` is the patient's local pose at time_s; `avatar_pose` (sized
  // for the skeleton) receives the avatar's. `tracking_valid` false fades the distortion out.
  const FrameReport& run(const Pose& tracked_pose, double time_s, Pose& avatar_pose,
                         bool tracking_valid = true);

  void set_distortion(const Distortion& distortion) { settings_.distortion = distortion; }
  const PipelineSettings& settings() const { return settings_; }
  // Forgets the temporal state (filters, IK swivel frames), e.g. between two recordings.
  void reset();

  // The tracked body in the last frame (its surface and its effectors).
  const BodyState& tracked_body() const { return state_; }
  std::span<const RigidTransform> tracked_global() const { return tracked_global_; }
  std::span<const RigidTransform> avatar_global() const { return avatar_global_; }

 private:
  const Skeleton& skeleton_;
  const BodyModel& body_;
  PipelineSettings settings_;
  BodyState state_;
  std::vector<RigidTransform> tracked_global_;
  std::vector<RigidTransform> avatar_global_;
  std::array<EgocentricCoordinates, kEffectorCount> coordinates_;
  std::array<LimbIkSolver, kEffectorCount> solvers_;
  std::array<OneEuroFilter, kEffectorCount> filters_;
  std::array<SpeedLimiter, kEffectorCount> speed_limiters_;
  TrackingLossFade tracking_fade_;
  FrameReport report_;
};

}  // namespace egoreach
