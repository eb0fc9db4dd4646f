#pragma once
// The named surface landmarks of a body calibration (the 31 points of the calibration
// files in ../shared/mocap, in their order) and the trunk and head mesh built on them.
// This is data: which joint each landmark hangs from, and which landmarks form triangles.

#include <array>
#include <optional>
#include <span>
#include <string_view>

#include "egoreach/core/skeleton/humanoid.h"

namespace egoreach {

enum class LandmarkKind { kMeshPoint, kLimbRadius };

struct Landmark {
  std::string_view name;
  LandmarkKind kind;
  // The canonical joint the point is attached to (mesh points) or the limb segment whose
  // radius it gives (limb radii).
  HumanoidJoint role;
  // The joint name used by the joint-relative calibration format when it differs from
  // the canonical role (e.g. "Spine2" for abdomenUp); empty otherwise.
  std::string_view calibration_joint;
};

inline constexpr int kLandmarkCount = 31;
std::span<const Landmark, kLandmarkCount> landmarks();
std::optional<int> landmark_index(std::string_view name);

// The trunk and head mesh as triples of landmark indices. Winding is not part of the
// data: the builder orients every triangle outwards.
std::span<const std::array<int, 3>> landmark_mesh();

}  // namespace egoreach
