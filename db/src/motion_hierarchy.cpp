#include "motion_hierarchy.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

namespace egoreach::db::detail {

namespace {

// Candidate parents of joint j: joint 0 and the 32 joints before j (a recorded skeleton
// lists each joint close after its parent); bounds the search for very large rigs.
constexpr int kParentWindow = 32;

glm::dvec3 offset_in(const JointSample& parent, const JointSample& child) {
  const glm::dquat r = glm::normalize(glm::dquat(parent.rotation_world));
  return glm::conjugate(r) * glm::dvec3(child.position_world_m - parent.position_world_m);
}

}  // namespace

Skeleton infer_skeleton(std::span<const JointSample> frames_world, int joint_count) {
  assert(joint_count >= 1);
  assert(frames_world.size() % static_cast<std::size_t>(joint_count) == 0);
  const auto n = static_cast<std::size_t>(joint_count);
  const std::size_t frames = frames_world.size() / n;
  Skeleton skeleton;
  const glm::vec3 root_offset = frames == 0 ? glm::vec3(0.0f) : frames_world[0].position_world_m;
  skeleton.add_joint("joint0", kNoJoint, root_offset);
  std::vector<int> candidates;
  for (int j = 1; j < joint_count; ++j) {
    candidates.assign({0});
    for (int p = std::max(1, j - kParentWindow); p < j; ++p)
      candidates.push_back(p);
    int best = 0;
    double best_deviation = std::numeric_limits<double>::infinity();
    double best_length = 0.0;
    glm::dvec3 best_offset(0.0);
    for (const int p : candidates) {
      if (frames == 0)
        break;
      const glm::dvec3 first = offset_in(frames_world[static_cast<std::size_t>(p)],
                                         frames_world[static_cast<std::size_t>(j)]);
      double deviation = 0.0;
      for (std::size_t f = 1; f < frames && deviation <= best_deviation + 1e-9; ++f) {
        const JointSample* frame = frames_world.data() + f * n;
        deviation = std::max(deviation, glm::length(offset_in(frame[p], frame[j]) - first));
      }
      const double length = glm::length(first);
      // Among parents that hold the joint equally still, the nearest one.
      const bool better = deviation < best_deviation - 1e-9 ||
                          (deviation <= best_deviation + 1e-9 && length < best_length);
      if (std::isfinite(deviation) && std::isfinite(length) && better) {
        best = p;
        best_deviation = deviation;
        best_length = length;
        best_offset = first;
      }
    }
    skeleton.add_joint("joint" + std::to_string(j), best, glm::vec3(best_offset));
  }
  return skeleton;
}

}  // namespace egoreach::db::detail
