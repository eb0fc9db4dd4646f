#pragma once
// The desktop's view of the seated patient: from in front, to the side of the playing hand
// and a little above, looking at the chest, so that the whole reaching arm, the targets on
// the body and in the air, and the question panel are in view. The therapist watches a
// headset session from it, and a patient without a headset plays in it (the hand goes
// where the cursor points).
// Units: metres, radians; frame: world.

#include "egoreach/core/task/thesis_targets.h"
#include "render/camera.h"
#include "render/room.h"

namespace egoreach::desktop {

inline constexpr float kObserverFovRad = 1.0f;  // vertical, about 57 degrees

render::Camera observer_camera(const render::RoomLayout& room, task::Handedness hand, float aspect);

}  // namespace egoreach::desktop
