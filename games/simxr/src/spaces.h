#pragma once
// Reference spaces (VIEW, LOCAL, STAGE) and action spaces, located at a time from the
// session's pose source. STAGE is the world: the floor at y = 0, where the scripted
// patient's chair stands. LOCAL has its origin at the head's position when the session was
// created, its -Z along the head's forward direction then, turned about Y only. VIEW follows
// the head (between the eyes). An action space follows its pose action's bound component
// (grip or aim, or a tracker's grip) while the action is active.

#include <optional>

#include <openxr/openxr.h>

#include "egoreach/core/skeleton/pose.h"
#include "pose_source.h"
#include "runtime.h"

namespace egoreach::simxr {

// LOCAL's origin in STAGE for the devices at the session's start.
RigidTransform local_space_origin(const DeviceSample& start);

// The devices at `time` (an XrTime on the session's clock).
const DeviceSample& sample_devices(Session& session, XrTime time);

// Where `space` is in STAGE at `time`; nullopt when it is not located then (an inactive
// action, an untracked device).
std::optional<RigidTransform> locate_in_stage(Session& session, const Space& space, XrTime time);

// The pose a pose action reads for one device (device_paths.h), by the component it is
// bound to ("/input/grip/pose" or, on a controller, "/input/aim/pose").
std::optional<RigidTransform> device_pose(const DeviceSample& sample, int device,
                                          const std::string& component);

}  // namespace egoreach::simxr
