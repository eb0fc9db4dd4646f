#include "egoreach/core/skeleton/skeleton.h"

#include <cassert>

namespace egoreach {

JointIndex Skeleton::add_joint(std::string name, JointIndex parent, glm::vec3 rest_offset_m) {
  assert(parent == kNoJoint || (parent >= 0 && parent < joint_count()));
  assert(parent != kNoJoint || names_.empty());  // a single root, first
  names_.push_back(std::move(name));
  parents_.push_back(parent);
  rest_offsets_m_.push_back(rest_offset_m);
  end_sites_m_.emplace_back();
  return joint_count() - 1;
}

void Skeleton::set_end_site(JointIndex joint, glm::vec3 offset_m) {
  assert(joint >= 0 && joint < joint_count());
  end_sites_m_[joint] = offset_m;
}

JointIndex Skeleton::find(std::string_view name) const {
  for (JointIndex i = 0; i < joint_count(); ++i) {
    if (names_[i] == name)
      return i;
  }
  return kNoJoint;
}

bool Skeleton::is_ancestor_or_self(JointIndex ancestor, JointIndex joint) const {
  for (JointIndex j = joint; j != kNoJoint; j = parents_[j]) {
    if (j == ancestor)
      return true;
  }
  return false;
}

}  // namespace egoreach
