#pragma once
// The avatar as solid shapes, from the displayed (distorted) pose: the trunk and head mesh
// of the body model as flat-shaded triangles, a capsule for every limb segment of the body
// model, the feet, and each hand drawn as a palm with four fingers and a thumb on the hand's
// own capsule (so where it points and which way the palm faces read at a glance, and a
// touch on the body looks like one).
// Units: metres; frame: world.

#include <array>
#include <span>

#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "render/draw_list.h"

namespace egoreach::render {

class AvatarGeometry {
 public:
  // Finds how each palm faces in the skeleton's rest pose: downwards for a hand held out
  // level, towards the body's midline for one hanging (skeleton and body must match).
  AvatarGeometry(const Skeleton& skeleton, const BodyModel& body);

  // `state` is the avatar's surface in this frame and `global` its joints (the same pose).
  void append(const BodyModel& body, const BodyState& state, std::span<const RigidTransform> global,
              DrawList& out) const;

  // The palm's outward normal and the thumb's side, unit, in the hand joint's frame.
  struct HandFrame {
    glm::vec3 palm_normal_joint{0.0f, 0.0f, 1.0f};
    glm::vec3 thumb_side_joint{1.0f, 0.0f, 0.0f};
  };
  const HandFrame& hand_frame(Effector hand) const {
    return hands_[hand == Effector::kLeftHand ? 0 : 1];
  }

 private:
  void append_hand(const BodyModel& body, const BodyState& state,
                   std::span<const RigidTransform> global, Effector hand, DrawList& out) const;

  std::array<HandFrame, 2> hands_{};  // left, right
};

}  // namespace egoreach::render
