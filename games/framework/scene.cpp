#include "framework/scene.h"

namespace egoreach::games {

const char* to_string(TargetState state) {
  switch (state) {
    case TargetState::kHidden:
      return "hidden";
    case TargetState::kShown:
      return "shown";
    case TargetState::kHeld:
      return "held";
    case TargetState::kActivated:
      break;
  }
  return "activated";
}

}  // namespace egoreach::games
