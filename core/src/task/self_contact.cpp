#include "egoreach/core/task/self_contact.h"

namespace egoreach::task {

SelfContact detect_self_contact(const BodyModel& body, const BodyState& state, Effector effector,
                                EgocentricCoordinates& scratch, float threshold_m) {
  EgocentricParams gaps_only;  // only the gaps count: any state will do, frames or not
  gaps_only.local_parameters = false;
  encode_effector(body, state, effector, gaps_only, scratch);
  SelfContact contact;
  contact.gap_m = scratch.nearest_gap_m;
  contact.element = scratch.nearest_element;
  contact.touching = contact.element >= 0 && contact.gap_m < threshold_m;
  return contact;
}

}  // namespace egoreach::task
