#pragma once
// Small BVH files of the default humanoid for the command tests, so that they run without
// ../shared/mocap: metres, 6 channels on the root, 3 rotations on every other joint.

#include <cmath>
#include <string>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/simulation/default_humanoid.h"

namespace egoreach::test {

// `frames` frames of a sway of `rotation_scale_deg` on every joint, the root `root_x_m` aside.
inline std::string humanoid_bvh(int frames, float height_m = 1.7f, double root_x_m = 0.0,
                                double rotation_scale_deg = 5.0) {
  BvhMotion m;
  m.skeleton = simulation::make_default_humanoid(height_m);
  const int joints = m.skeleton.joint_count();
  for (JointIndex j = 0; j < joints; ++j) {
    if (j == 0) {
      m.channels.push_back({BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition,
                            BvhChannel::kZrotation, BvhChannel::kXrotation,
                            BvhChannel::kYrotation});
    } else {
      m.channels.push_back(
          {BvhChannel::kZrotation, BvhChannel::kXrotation, BvhChannel::kYrotation});
    }
    m.first_channel.push_back(m.channels_per_frame);
    m.channels_per_frame += static_cast<int>(m.channels.back().size());
  }
  m.frame_count = frames;
  m.frame_time_s = 1.0 / 90.0;
  for (int f = 0; f < frames; ++f) {
    const glm::vec3 root = m.skeleton.rest_offset_m(0);
    m.values.insert(m.values.end(), {root.x + root_x_m, root.y, root.z, 0.0, 0.0, 0.0});
    for (JointIndex j = 1; j < joints; ++j) {
      for (int a = 0; a < 3; ++a)
        m.values.push_back(rotation_scale_deg * std::sin(0.07 * f + j + 2.1 * a));
    }
  }
  return format_bvh(m);
}

}  // namespace egoreach::test
