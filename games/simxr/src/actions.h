#pragma once
// Action sets, actions, suggested bindings and the simulated controllers' inputs. At
// xrAttachSessionActionSets the runtime chooses one interaction profile for both hands among
// those the application suggested, in this order: Oculus Touch, Valve Index, HTC Vive,
// Microsoft motion controller, Khronos simple controller, then the others of OpenXR 1.0.
// The simulated controllers press only select: every select or trigger component (click,
// value, touch) reads the patient's select button; every other button, trigger, squeeze,
// thumbstick or trackpad reads released (0).

#include <string>

#include "pose_source.h"

namespace egoreach::simxr {

// The value a bound input component of one hand reads.
float component_value(const DeviceSample& sample, int hand, const std::string& subpath);

}  // namespace egoreach::simxr
