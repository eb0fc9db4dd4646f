#include "egoreach/core/body/body_model.h"

namespace egoreach {

const char* effector_name(Effector effector) {
  switch (effector) {
    case Effector::kLeftHand:
      return "LeftHand";
    case Effector::kRightHand:
      return "RightHand";
    case Effector::kLeftFoot:
      return "LeftFoot";
    case Effector::kRightFoot:
      return "RightFoot";
  }
  return "?";
}

HumanoidJoint BodyModel::element_role(int element) const {
  if (is_triangle(element))
    return points[triangles[element].points[0]].role;
  return capsules[element - triangles.size()].role;
}

}  // namespace egoreach
