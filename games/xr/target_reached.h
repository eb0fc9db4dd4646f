#pragma once
// When the patient reached a target, for the controller's haptic pulse: the active target
// was held (its dwell running) in the previous frame, and now it is activated, or the game
// replaced it (the calibration task shows one target at a time). Letting go before the
// dwell ends, a target missed at its time limit (hidden) or a trial that timed out gives no
// pulse.

#include <string>

#include "framework/scene.h"

namespace egoreach::xr {

class TargetReachedDetector {
 public:
  // This frame's scene (after the game's update); true once per reached target.
  bool update(const games::Scene& scene);

 private:
  int held_index_ = -1;  // the target held in the previous frame; -1: none
  std::string held_name_;
};

}  // namespace egoreach::xr
