#include "egoreach/core/body/surface_landmarks.h"

#include <vector>

namespace egoreach {
namespace {

using H = HumanoidJoint;
using K = LandmarkKind;

constexpr std::array<Landmark, kLandmarkCount> kLandmarks = {{
    {"chestRight", K::kMeshPoint, H::kChest, ""},
    {"chestLeft", K::kMeshPoint, H::kChest, ""},
    {"abdomenRight", K::kMeshPoint, H::kSpine, ""},
    {"abdomenLeft", K::kMeshPoint, H::kSpine, ""},
    {"hipRight", K::kMeshPoint, H::kHips, ""},
    {"hipLeft", K::kMeshPoint, H::kHips, ""},
    {"thighRight", K::kLimbRadius, H::kRightUpperLeg, ""},
    {"thighLeft", K::kLimbRadius, H::kLeftUpperLeg, ""},
    {"shinRight", K::kLimbRadius, H::kRightLowerLeg, ""},
    {"shinLeft", K::kLimbRadius, H::kLeftLowerLeg, ""},
    {"abdomenUp", K::kMeshPoint, H::kSpine, "Spine2"},
    {"armRight", K::kLimbRadius, H::kRightUpperArm, ""},
    {"foreRight", K::kLimbRadius, H::kRightLowerArm, ""},
    {"armLeft", K::kLimbRadius, H::kLeftUpperArm, ""},
    {"foreLeft", K::kLimbRadius, H::kLeftLowerArm, ""},
    {"headRight", K::kMeshPoint, H::kHead, ""},
    {"headLeft", K::kMeshPoint, H::kHead, ""},
    {"earRight", K::kMeshPoint, H::kHead, ""},
    {"earLeft", K::kMeshPoint, H::kHead, ""},
    {"chinRight", K::kMeshPoint, H::kHead, ""},
    {"chinLeft", K::kMeshPoint, H::kHead, ""},
    {"cheekRight", K::kMeshPoint, H::kHead, ""},
    {"cheekLeft", K::kMeshPoint, H::kHead, ""},
    {"mouth", K::kMeshPoint, H::kHead, ""},
    {"foreHead", K::kMeshPoint, H::kHead, ""},
    {"backHeadRight", K::kMeshPoint, H::kHead, ""},
    {"backHeadLeft", K::kMeshPoint, H::kHead, ""},
    {"backHead", K::kMeshPoint, H::kHead, ""},
    {"loinRight", K::kMeshPoint, H::kHips, ""},
    {"loinLeft", K::kMeshPoint, H::kHips, ""},
    {"loinUp", K::kMeshPoint, H::kSpine, "Spine1"},
}};

// Indices into kLandmarks, named for readability of the mesh below.
enum : int {
  kChestR = 0,
  kChestL = 1,
  kAbdR = 2,
  kAbdL = 3,
  kHipR = 4,
  kHipL = 5,
  kAbdUp = 10,
  kHeadR = 15,
  kHeadL = 16,
  kEarR = 17,
  kEarL = 18,
  kChinR = 19,
  kChinL = 20,
  kCheekR = 21,
  kCheekL = 22,
  kMouth = 23,
  kForeHead = 24,
  kBackHeadR = 25,
  kBackHeadL = 26,
  kBackHead = 27,
  kLoinR = 28,
  kLoinL = 29,
  kLoinUp = 30,
};

constexpr std::array<std::array<int, 3>, 37> kMesh = {{
    // Trunk, front: chest row, abdomen row, hip row.
    {kChestR, kAbdUp, kChestL},
    {kChestR, kAbdR, kAbdUp},
    {kChestL, kAbdUp, kAbdL},
    {kAbdR, kHipR, kAbdUp},
    {kAbdUp, kHipR, kHipL},
    {kAbdUp, kHipL, kAbdL},
    // Trunk, back and sides.
    {kChestR, kChestL, kLoinUp},
    {kChestR, kLoinUp, kLoinR},
    {kChestL, kLoinL, kLoinUp},
    {kChestR, kLoinR, kAbdR},
    {kAbdR, kLoinR, kHipR},
    {kChestL, kAbdL, kLoinL},
    {kAbdL, kHipL, kLoinL},
    // Trunk, bottom.
    {kHipR, kLoinR, kLoinL},
    {kHipR, kLoinL, kHipL},
    // Face.
    {kHeadR, kForeHead, kHeadL},
    {kHeadR, kCheekR, kForeHead},
    {kHeadL, kForeHead, kCheekL},
    {kCheekR, kMouth, kForeHead},
    {kForeHead, kMouth, kCheekL},
    {kCheekR, kChinR, kMouth},
    {kMouth, kChinR, kChinL},
    {kMouth, kChinL, kCheekL},
    // Sides of the head.
    {kHeadR, kEarR, kCheekR},
    {kCheekR, kEarR, kChinR},
    {kHeadL, kCheekL, kEarL},
    {kCheekL, kChinL, kEarL},
    // Back of the head.
    {kHeadR, kBackHeadR, kEarR},
    {kHeadL, kEarL, kBackHeadL},
    {kHeadR, kHeadL, kBackHeadR},
    {kHeadL, kBackHeadL, kBackHeadR},
    {kBackHeadR, kBackHead, kEarR},
    {kBackHeadL, kEarL, kBackHead},
    {kBackHeadR, kBackHeadL, kBackHead},
    // Under the jaw.
    {kEarR, kChinR, kChinL},
    {kEarR, kChinL, kEarL},
    {kEarR, kEarL, kBackHead},
}};

}  // namespace

std::span<const Landmark, kLandmarkCount> landmarks() {
  return kLandmarks;
}

std::optional<int> landmark_index(std::string_view name) {
  for (int i = 0; i < kLandmarkCount; ++i) {
    if (kLandmarks[i].name == name)
      return i;
  }
  return std::nullopt;
}

std::span<const std::array<int, 3>> landmark_mesh() {
  return kMesh;
}

}  // namespace egoreach
