#pragma once
// The skin targets of the thesis task (section 4.4.1, figure 4.1), picked by handedness: for
// a right-handed patient the right hand reaches the chest target on the contralateral (left)
// shoulder area (the chestLeft landmark) and the leg target on the ipsilateral (right)
// thigh (the top of the RightUpperLeg capsule, halfway to the knee). A left-handed patient
// gets the mirror image: left hand, chestRight, LeftUpperLeg.

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/result.h"
#include "egoreach/core/task/body_target.h"

namespace egoreach::task {

enum class Handedness { kRight, kLeft };
const char* to_string(Handedness handedness);

Effector reaching_hand(Handedness handedness);

struct ThesisTargets {
  Target chest;
  Target leg;
};

inline constexpr float kThesisTargetRadiusM = 0.06f;

Result<ThesisTargets> thesis_targets(const BodyModel& body, Handedness handedness,
                                     float radius_m = kThesisTargetRadiusM);

}  // namespace egoreach::task
