#include "body_axes.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

namespace egoreach::tracking::detail {
namespace {

// Below this length a difference of metre-scale positions has no direction.
constexpr float kMinLengthM = 1e-4f;

std::optional<glm::vec3> unit(glm::vec3 v) {
  const float length = glm::length(v);
  if (!(length > kMinLengthM))
    return std::nullopt;
  return v / length;
}

glm::vec3 position(const HumanoidMap& humanoid, std::span<const RigidTransform> global,
                   HumanoidJoint joint) {
  return global[humanoid[joint]].translation_m;
}

}  // namespace

std::optional<BodyAxes> body_axes(const HumanoidMap& humanoid,
                                  std::span<const RigidTransform> global) {
  const std::optional<glm::vec3> left =
      unit(position(humanoid, global, HumanoidJoint::kLeftUpperArm) -
           position(humanoid, global, HumanoidJoint::kRightUpperArm));
  if (!left)
    return std::nullopt;
  const glm::vec3 rise = position(humanoid, global, HumanoidJoint::kHead) -
                         position(humanoid, global, HumanoidJoint::kHips);
  const std::optional<glm::vec3> up = unit(rise - glm::dot(rise, *left) * *left);
  if (!up)
    return std::nullopt;
  return BodyAxes{*left, *up, glm::cross(*left, *up)};
}

std::optional<HandAxes> hand_axes(const HumanoidMap& humanoid,
                                  std::span<const RigidTransform> global, const BodyAxes& body,
                                  int side) {
  const bool left = side == kLeft;
  const HumanoidJoint lower = left ? HumanoidJoint::kLeftLowerArm : HumanoidJoint::kRightLowerArm;
  const HumanoidJoint hand = left ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand;
  const std::optional<glm::vec3> distal =
      unit(position(humanoid, global, hand) - position(humanoid, global, lower));
  if (!distal)
    return std::nullopt;
  // A unit distal direction leaves a radial component of at least sin(8 degrees).
  const glm::vec3 forward_perp = body.forward - glm::dot(body.forward, *distal) * *distal;
  if (glm::length(forward_perp) < 0.14f)
    return std::nullopt;
  const glm::vec3 radial = glm::normalize(forward_perp);
  // Mirror images: the right palm faces radial x distal, the left one distal x radial.
  const glm::vec3 palmar = left ? glm::cross(*distal, radial) : glm::cross(radial, *distal);
  return HandAxes{*distal, radial, palmar};
}

glm::quat rotation_from_axes(glm::vec3 x, glm::vec3 y, glm::vec3 z) {
  return glm::normalize(glm::quat_cast(glm::mat3(x, y, z)));
}

}  // namespace egoreach::tracking::detail
