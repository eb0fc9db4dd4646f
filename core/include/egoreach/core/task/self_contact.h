#pragma once
// Self-contact on the body model: the gap between an effector's own surface (its capsule,
// body_model.h) and the nearest body element it is encoded against, i.e. the egocentric
// encoding's nearest_gap_m. Below kSelfContactGapM the hand touches the body (a negative
// gap, a slight penetration of the crude body, is a touch too).
// Units: metres; frame: world.

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/egocentric/egocentric_coordinates.h"

namespace egoreach::task {

// 1 cm: the crude body (capsules and a coarse mesh) is off the real skin by about that much.
inline constexpr float kSelfContactGapM = 0.01f;

struct SelfContact {
  float gap_m = 0.0f;     // effector surface to the nearest element
  int element = -1;       // that element (body element index)
  bool touching = false;  // gap_m < the threshold
};

// `scratch` must have been sized with reserve_coordinates(body, scratch): no allocation.
SelfContact detect_self_contact(const BodyModel& body, const BodyState& state, Effector effector,
                                EgocentricCoordinates& scratch,
                                float threshold_m = kSelfContactGapM);

}  // namespace egoreach::task
