#pragma once
// The answer to the detection question "Did the movements you saw exactly correspond to the
// movements you performed?" (SPEC section 4). "yes" = no difference seen; "no" = the
// distortion was noticed. Every estimator reports as JND the level where P(no) = 0.5.

namespace egoreach::calibration {

enum class Answer { yes, no };

}  // namespace egoreach::calibration
