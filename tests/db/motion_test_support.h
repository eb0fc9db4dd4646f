#pragma once
// Shared by the motion recording tests and benchmarks: motion as the recording writer
// receives it (world-frame joint samples: a BVH file posed by forward kinematics at its
// own rate or resampled, and a small synthetic rig), and the errors between two motions
// measured here, independently of the codec. Metres, seconds, radians.

#include <string>
#include <vector>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/db/motion_format.h"

namespace egoreach::db::testing {

struct WorldMotion {
  Skeleton skeleton;
  std::vector<MotionFrame> frames;
  double rate_hz = 0.0;
  double duration_s() const { return static_cast<double>(frames.size()) / rate_hz; }
};

// The world-frame samples of one local pose.
std::vector<JointSample> world_samples(const Skeleton& skeleton, const Pose& pose);

// Every frame of `motion`, times from `start_s`.
WorldMotion world_motion(const BvhMotion& motion, double start_s = 0.0);
// `motion` sampled at `rate_hz` over its whole duration (local rotations slerped,
// translations interpolated linearly between the two nearest frames).
WorldMotion resampled_world_motion(const BvhMotion& motion, double rate_hz, double start_s = 0.0);

// Hips, Slide (0.2 m above, its local translation animated: +-0.1 m along Y) and Hand
// (0.3 m along X from Slide) at 90 Hz; the hips move and turn about Y by `yaw_rad_s`, the
// hand swings about X.
WorldMotion sliding_joint_motion(int frames, float yaw_rad_s);

// The angle between two rotations, 2 asin(|vector part of a b*|): exact at small angles,
// where acos of a dot product is not.
double rotation_angle_rad(const glm::quat& a, const glm::quat& b);

struct MotionErrors {
  double position_m = 0.0;
  double rotation_rad = 0.0;
  double time_s = 0.0;
};
// Largest errors of `b` against `a` over every joint of every frame (same counts).
MotionErrors compare_motion(const std::vector<MotionFrame>& a, const std::vector<MotionFrame>& b);

}  // namespace egoreach::db::testing
