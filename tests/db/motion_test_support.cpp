#include "motion_test_support.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace egoreach::db::testing {

std::vector<JointSample> world_samples(const Skeleton& skeleton, const Pose& pose) {
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, pose, global);
  std::vector<JointSample> out(global.size());
  for (std::size_t j = 0; j < global.size(); ++j)
    out[j] = {global[j].translation_m, global[j].rotation};
  return out;
}

WorldMotion world_motion(const BvhMotion& motion, double start_s) {
  WorldMotion out;
  out.skeleton = motion.skeleton;
  out.rate_hz = 1.0 / motion.frame_time_s;
  Pose pose = make_rest_pose(motion.skeleton);
  for (int f = 0; f < motion.frame_count; ++f) {
    motion.pose_at(f, pose);
    out.frames.push_back({start_s + f * motion.frame_time_s, world_samples(motion.skeleton, pose)});
  }
  return out;
}

WorldMotion resampled_world_motion(const BvhMotion& motion, double rate_hz, double start_s) {
  WorldMotion out;
  out.skeleton = motion.skeleton;
  out.rate_hz = rate_hz;
  const double duration_s = (motion.frame_count - 1) * motion.frame_time_s;
  const int frames = static_cast<int>(std::floor(duration_s * rate_hz)) + 1;
  Pose a = make_rest_pose(motion.skeleton), b = a, pose = a;
  for (int k = 0; k < frames; ++k) {
    const double u = k / rate_hz / motion.frame_time_s;
    const int i = std::min(static_cast<int>(std::floor(u)), motion.frame_count - 1);
    const int next = std::min(i + 1, motion.frame_count - 1);
    const auto w = static_cast<float>(u - i);
    motion.pose_at(i, a);
    motion.pose_at(next, b);
    for (int j = 0; j < pose.joint_count(); ++j) {
      pose.local_rotations[j] = glm::slerp(a.local_rotations[j], b.local_rotations[j], w);
      pose.local_translations_m[j] =
          a.local_translations_m[j] + w * (b.local_translations_m[j] - a.local_translations_m[j]);
    }
    out.frames.push_back({start_s + k / rate_hz, world_samples(motion.skeleton, pose)});
  }
  return out;
}

WorldMotion sliding_joint_motion(int frames, float yaw_rad_s) {
  WorldMotion out;
  out.skeleton.add_joint("Hips", kNoJoint, {0, 1, 0});
  out.skeleton.add_joint("Slide", 0, {0, 0.2f, 0});
  out.skeleton.add_joint("Hand", 1, {0.3f, 0, 0});
  out.rate_hz = 90.0;
  for (int f = 0; f < frames; ++f) {
    const float t = static_cast<float>(f) / 90.0f;
    Pose pose = make_rest_pose(out.skeleton);
    pose.local_translations_m[0].x += 0.1f * t;
    pose.local_rotations[0] = glm::angleAxis(yaw_rad_s * t, glm::vec3(0, 1, 0));
    pose.local_translations_m[1].y += 0.1f * std::sin(2 * t);
    pose.local_rotations[2] = glm::angleAxis(std::sin(t), glm::vec3(1, 0, 0));
    out.frames.push_back({f / 90.0, world_samples(out.skeleton, pose)});
  }
  return out;
}

double rotation_angle_rad(const glm::quat& a, const glm::quat& b) {
  const glm::dquat d =
      glm::normalize(glm::dquat(a)) * glm::conjugate(glm::normalize(glm::dquat(b)));
  return 2.0 * std::asin(std::min(1.0, glm::length(glm::dvec3(d.x, d.y, d.z))));
}

MotionErrors compare_motion(const std::vector<MotionFrame>& a, const std::vector<MotionFrame>& b) {
  MotionErrors e;
  for (std::size_t f = 0; f < a.size(); ++f) {
    e.time_s = std::max(e.time_s, std::abs(a[f].time_s - b[f].time_s));
    for (std::size_t j = 0; j < a[f].joints.size(); ++j) {
      const JointSample& x = a[f].joints[j];
      const JointSample& y = b[f].joints[j];
      e.position_m = std::max(e.position_m, glm::distance(glm::dvec3(x.position_world_m),
                                                          glm::dvec3(y.position_world_m)));
      e.rotation_rad =
          std::max(e.rotation_rad, rotation_angle_rad(x.rotation_world, y.rotation_world));
    }
  }
  return e;
}

}  // namespace egoreach::db::testing
