#pragma once
// A joint hierarchy with its rest offsets. Joints are stored parent-first: parent(i) < i
// for every joint but the root, so a single forward pass computes global transforms.
// Units: metres. Frames: each offset is expressed in its parent joint's frame.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace egoreach {

using JointIndex = int;
inline constexpr JointIndex kNoJoint = -1;

class Skeleton {
 public:
  // Appends a joint; `parent` must already exist (or be kNoJoint for the root).
  JointIndex add_joint(std::string name, JointIndex parent, glm::vec3 rest_offset_m);
  // A BVH "End Site": a leaf point below `joint`, kept so files round-trip.
  void set_end_site(JointIndex joint, glm::vec3 offset_m);

  int joint_count() const { return static_cast<int>(names_.size()); }
  const std::string& name(JointIndex joint) const { return names_[joint]; }
  JointIndex parent(JointIndex joint) const { return parents_[joint]; }
  glm::vec3 rest_offset_m(JointIndex joint) const { return rest_offsets_m_[joint]; }
  void set_rest_offset_m(JointIndex joint, glm::vec3 offset_m) {
    rest_offsets_m_[joint] = offset_m;
  }
  const std::optional<glm::vec3>& end_site_m(JointIndex joint) const { return end_sites_m_[joint]; }

  // Exact, case-sensitive name lookup; kNoJoint when absent.
  JointIndex find(std::string_view name) const;
  // True when `ancestor` is `joint` or lies on the path from `joint` to the root.
  bool is_ancestor_or_self(JointIndex ancestor, JointIndex joint) const;

 private:
  std::vector<std::string> names_;
  std::vector<JointIndex> parents_;
  std::vector<glm::vec3> rest_offsets_m_;
  std::vector<std::optional<glm::vec3>> end_sites_m_;
};

}  // namespace egoreach
