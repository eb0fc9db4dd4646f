#pragma once
// Where a frame goes once the game has updated it: a headset's eyes (games/xr), the desktop
// window (games/desktop); headless sessions have none. The presenter sees what the patient
// must see: the avatar in the displayed (distorted) pose, the game's scene with its targets
// and question. A presenter that can show no more frames (the runtime lost the session, a
// swapchain failed) says so; the session then stops, its finished trials kept.
// Units: seconds (session clock), metres, dB; frame: world.

#include <span>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "framework/scene.h"

namespace egoreach::games {

struct PresentedFrame {
  double time_s = 0.0;
  const Scene* scene = nullptr;                    // after this frame's update
  const BodyModel* body = nullptr;                 // the patient's (and the avatar's) body
  const BodyState* tracked = nullptr;              // the patient's real body this frame
  const BodyState* displayed = nullptr;            // the avatar, as shown
  std::span<const RigidTransform> avatar_global;   // the avatar's joints
  std::span<const RigidTransform> tracked_global;  // the patient's joints
  double gain_db = 0.0;                            // the gain the pipeline applied
};

class FramePresenter {
 public:
  virtual ~FramePresenter() = default;
  // Shows the frame. Called once per frame, after the game's update and before the input
  // is asked for an answer (so a panel shown this frame can be pointed at).
  virtual Status present(const PresentedFrame& frame) = 0;
};

}  // namespace egoreach::games
