#pragma once
// XR_EXT_hand_tracking (revision 4, as OpenXR 1.0.20's headers define it), offered when
// EGOREACH_SIMXR_HAND_TRACKING=1: the system supports hand tracking
// (XrSystemHandTrackingPropertiesEXT), a hand tracker per hand reports the 26 joints of
// XR_HAND_JOINT_SET_DEFAULT_EXT with their radii, at the poses tracking::derive_tracked_devices
// gives them on the replayed or scripted body. The skeletons have no finger joints: the
// joints are those of an open flat hand, rigid on the Hand joint and scaled to the rig's
// forearm (headset_model.h), so fingers never bend. A hand is active (every joint's position
// and orientation valid and tracked) while the session is focused and the base space is
// located; otherwise inactive, every joint's flags 0. No joint velocities (flags 0).

#include "runtime.h"

namespace egoreach::simxr {

// Fills the XrSystemHandTrackingPropertiesEXT in an XrSystemProperties chain, if any.
void fill_hand_tracking_properties(const Instance& instance, XrSystemProperties& properties);

}  // namespace egoreach::simxr
