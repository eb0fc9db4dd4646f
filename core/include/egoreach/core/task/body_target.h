#pragma once
// Targets of the reaching games: on the body surface (a named landmark of the trunk and
// head mesh, or a point on a limb capsule's surface), so that they move with the body, or
// fixed in the air. A skin target is reached by a self-contact on that spot; an air target
// by bringing the palm centre within its radius.
// Units: metres; frames: world unless a name says otherwise.

#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/result.h"
#include "egoreach/core/task/self_contact.h"

namespace egoreach::task {

enum class TargetPlacement { kLandmark, kCapsuleSurface, kAir };

struct Target {
  std::string name;
  TargetPlacement placement = TargetPlacement::kAir;
  int point = -1;               // kLandmark: index into BodyModel::points
  int capsule = -1;             // kCapsuleSurface: index into BodyModel::capsules
  float axial_fraction = 0.5f;  // kCapsuleSurface: 0 at the start joint, 1 at the end joint
  // kCapsuleSurface: the surface direction from the axis, in the capsule's frame
  // (BodyState::capsule_frame: x the trunk's right, y the axis, z the limb's front; for a
  // seated thigh, z is the top of the thigh).
  glm::vec3 direction_capsule{0.0f, 0.0f, 1.0f};
  glm::vec3 air_pos_world_m{0.0f};  // kAir
  float radius_m = 0.05f;           // how near the hand must come to count as on the target
};

// Errors name the landmark or capsule that the body lacks.
Result<Target> landmark_target(const BodyModel& body, std::string_view landmark_name,
                               float radius_m);
Result<Target> capsule_target(const BodyModel& body, std::string_view capsule_name,
                              float axial_fraction, glm::vec3 direction_capsule, float radius_m);
Target air_target(std::string name, glm::vec3 pos_world_m, float radius_m);

// Where the target is in this pose (skin targets follow the body).
glm::vec3 target_position_world_m(const BodyModel& body, const BodyState& state,
                                  const Target& target);

// The hand as the targets see it: its palm centre, its own capsule, and its gap to the body.
struct HandSample {
  glm::vec3 palm_world_m{0.0f};
  glm::vec3 capsule_start_world_m{0.0f};  // wrist
  glm::vec3 capsule_end_world_m{0.0f};    // fingertips
  float radius_m = 0.0f;
  float body_gap_m = 1.0f;  // SelfContact::gap_m
};
HandSample hand_sample(const BodyModel& body, const BodyState& state, Effector effector,
                       float body_gap_m);

// Skin target: a self-contact (body_gap_m < contact_gap_m) with the target's point within
// radius_m of the hand's capsule surface. Air target: palm centre within radius_m.
bool hand_on_target(const HandSample& hand, const Target& target, glm::vec3 target_pos_world_m,
                    float contact_gap_m = kSelfContactGapM);

// Shoulder (upper-arm joint) to palm centre with the arm straight: upper arm + forearm +
// the palm's offset along the hand, in this pose.
float arm_length_m(const BodyModel& body, const BodyState& state, Effector hand);

}  // namespace egoreach::task
