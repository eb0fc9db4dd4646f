#pragma once
// The body's anatomical directions in a pose, read from its joints (private to
// core/tracking): left from the right shoulder to the left one, up from the hips to the
// head made perpendicular to left, forward = left x up. For a hand: distal along the
// forearm (the wrist is straight in the poses this is read in), radial towards the thumb
// (the body's forward, which the thumbs point to with the arms out palms down or hanging
// at the sides) and palmar out of the palm.
// Frame: world; unit vectors.

#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "egoreach/core/skeleton/humanoid.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::tracking::detail {

struct BodyAxes {
  glm::vec3 left{1.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  glm::vec3 forward{0.0f, 0.0f, 1.0f};
};

struct HandAxes {
  glm::vec3 distal{0.0f};
  glm::vec3 radial{0.0f};
  glm::vec3 palmar{0.0f};
};

// nullopt when the shoulders coincide or the head is on the line between them.
std::optional<BodyAxes> body_axes(const HumanoidMap& humanoid,
                                  std::span<const RigidTransform> global);

// side: kLeft or kRight (tracked_devices.h). nullopt when the forearm has no length or
// points along the body's forward direction.
std::optional<HandAxes> hand_axes(const HumanoidMap& humanoid,
                                  std::span<const RigidTransform> global, const BodyAxes& body,
                                  int side);

// The rotation whose columns are x, y, z (orthonormal, right-handed).
glm::quat rotation_from_axes(glm::vec3 x, glm::vec3 y, glm::vec3 z);

}  // namespace egoreach::tracking::detail
