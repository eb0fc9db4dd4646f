#pragma once
// Where the tracked pose comes from, frame by frame: a simulated patient (synthetic or a
// BVH replay), a headset (games/xr) or the desktop's mouse (games/desktop). A driven input
// watches the scene (the go signals and where the displayed hand is) and answers the
// detection question; a recording or a real patient ignores the scene.
// Units: seconds (session clock, non-decreasing), metres; frame: world.

#include <optional>

#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/core/task/body_target.h"
#include "framework/form_page.h"
#include "framework/scene.h"

namespace egoreach::games {

class InputSource {
 public:
  virtual ~InputSource() = default;
  virtual const Skeleton& skeleton() const = 0;
  // Sees the scene as shown at time_s, with the displayed hand of the previous frame.
  virtual void observe(const Scene& scene, const task::HandSample& displayed_hand,
                       double time_s) = 0;
  // The tracked local pose at time_s; `pose` sized for skeleton(). Allocation-free.
  virtual void pose_at(double time_s, Pose& pose) = 0;
  // False for a frame the tracker lost (the pipeline then fades the distortion out).
  virtual bool tracking_valid(double /*time_s*/) const { return true; }
  // The answer to "Did the movements you saw exactly correspond to the movements you
  // performed?" after a trial at gain_db (signed), asked once per frame from the frame the
  // question appears (time_s) until there is one: a simulated patient answers at once, a
  // patient pointing at the panel's buttons when they press select.
  virtual std::optional<calibration::Answer> answer_question(double gain_db, double time_s) = 0;
  // What the patient did on the questionnaire page the scene shows (Scene::form), asked once
  // per frame while it is shown; none for an input nobody answers with.
  virtual std::optional<FormAction> form_action(double /*time_s*/) { return std::nullopt; }
};

}  // namespace egoreach::games
