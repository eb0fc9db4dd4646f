#pragma once
// XR_HTCX_vive_tracker_interaction (revision 1, as OpenXR 1.0.20's headers define it), offered
// when EGOREACH_SIMXR_TRACKERS wears any tracker: the trackers of those roles are connected
// from the instance's creation (one XrEventDataViveTrackerConnectedHTCX each, queued then),
// listed by xrEnumerateViveTrackerPathsHTCX, bound through the
// /interaction_profiles/htc/vive_tracker_htcx profile and located at the pose
// tracking::derive_tracked_devices gives their mounts on the replayed or scripted body.
// Their buttons read released.

#include "runtime.h"

namespace egoreach::simxr {

// Interns the worn trackers' persistent and role paths and queues their connection events.
void connect_trackers(Instance& instance);

}  // namespace egoreach::simxr
