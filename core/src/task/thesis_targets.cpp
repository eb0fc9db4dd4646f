#include "egoreach/core/task/thesis_targets.h"

namespace egoreach::task {

const char* to_string(Handedness handedness) {
  return handedness == Handedness::kRight ? "right" : "left";
}

Effector reaching_hand(Handedness handedness) {
  return handedness == Handedness::kRight ? Effector::kRightHand : Effector::kLeftHand;
}

Result<ThesisTargets> thesis_targets(const BodyModel& body, Handedness handedness, float radius_m) {
  const bool right = handedness == Handedness::kRight;
  // Contralateral shoulder area, ipsilateral thigh.
  auto chest = landmark_target(body, right ? "chestLeft" : "chestRight", radius_m);
  if (!chest)
    return Error{chest.error()};
  auto leg = capsule_target(body, right ? "RightUpperLeg" : "LeftUpperLeg", 0.5f,
                            {0.0f, 0.0f, 1.0f}, radius_m);
  if (!leg)
    return Error{leg.error()};
  return ThesisTargets{std::move(chest).value(), std::move(leg).value()};
}

}  // namespace egoreach::task
