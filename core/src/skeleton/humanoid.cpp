// Humanoid mapping: joint names are normalised, split into a side (left / right / none)
// and a stem, and the stem is looked up in alias tables. The trunk roles Hips, Spine and
// Chest are found from the structure of the limbs first, so rigs that name their spine
// in unknown ways (spine05..spine01, Spine..Spine3, lowerback/upperback/thorax) still map.

#include "egoreach/core/skeleton/humanoid.h"

#include <algorithm>
#include <string>
#include <vector>

namespace egoreach {
namespace {

using H = HumanoidJoint;

constexpr std::array<std::string_view, kHumanoidJointCount> kCanonicalNames = {
    "Hips",          "Spine",         "Chest",         "Neck",         "Head",
    "LeftShoulder",  "LeftUpperArm",  "LeftLowerArm",  "LeftHand",     "RightShoulder",
    "RightUpperArm", "RightLowerArm", "RightHand",     "LeftUpperLeg", "LeftLowerLeg",
    "LeftFoot",      "RightUpperLeg", "RightLowerLeg", "RightFoot"};

// What the body model needs (see humanoid.h).
constexpr std::array<H, 14> kRequired = {
    H::kHips,          H::kHead,          H::kLeftUpperArm,  H::kLeftLowerArm, H::kLeftHand,
    H::kRightUpperArm, H::kRightLowerArm, H::kRightHand,     H::kLeftUpperLeg, H::kLeftLowerLeg,
    H::kLeftFoot,      H::kRightUpperLeg, H::kRightLowerLeg, H::kRightFoot};

// A normalised stem and the role it names. `rank` orders competing names for one role
// (lower wins: CMU has both lwrist and lhand, the hand is lhand); among equal ranks the
// joint nearest the root wins (Neck before Neck1, neck01 before neck02).
struct Alias {
  std::string_view stem;
  H role;
  int rank;
};

// Unsided names. Spine and Chest names are only a fallback for the structural rules.
constexpr Alias kCentreAliases[] = {
    {"hips", H::kHips, 0},      {"hip", H::kHips, 0},         {"pelvis", H::kHips, 0},
    {"root", H::kHips, 1},      {"spine", H::kSpine, 0},      {"lowerback", H::kSpine, 0},
    {"abdomen", H::kSpine, 1},  {"upperchest", H::kChest, 0}, {"chest", H::kChest, 0},
    {"thorax", H::kChest, 0},   {"spine3", H::kChest, 1},     {"spine2", H::kChest, 2},
    {"neck", H::kNeck, 0},      {"neck1", H::kNeck, 0},       {"neck01", H::kNeck, 0},
    {"neck02", H::kNeck, 0},    {"neck03", H::kNeck, 0},      {"lowerneck", H::kNeck, 0},
    {"upperneck", H::kNeck, 0}, {"head", H::kHead, 0},
};

// Sided names, given with the left role (the right one is the same role on the right).
constexpr Alias kSidedAliases[] = {
    // Mixamo, the mocap source rig and CMU-BVH spell them LeftShoulder, LeftArm, ...;
    // VRM/Unity leftShoulder, leftUpperArm, ...; MakeHuman clavicle.L, upperarm01.L,
    // lowerarm01.L (upperarm02 / lowerarm02 are twist joints: deliberately absent);
    // CMU clavicle, humerus, radius, wrist, hand; 3ds Max Biped "Bip01 L UpperArm".
    {"shoulder", H::kLeftShoulder, 0},   {"clavicle", H::kLeftShoulder, 0},
    {"collar", H::kLeftShoulder, 0},     {"arm", H::kLeftUpperArm, 0},
    {"upperarm", H::kLeftUpperArm, 0},   {"upperarm01", H::kLeftUpperArm, 0},
    {"humerus", H::kLeftUpperArm, 0},    {"shldr", H::kLeftUpperArm, 0},
    {"forearm", H::kLeftLowerArm, 0},    {"lowerarm", H::kLeftLowerArm, 0},
    {"lowerarm01", H::kLeftLowerArm, 0}, {"radius", H::kLeftLowerArm, 0},
    {"elbow", H::kLeftLowerArm, 1},      {"hand", H::kLeftHand, 0},
    {"wrist", H::kLeftHand, 1},          {"upleg", H::kLeftUpperLeg, 0},
    {"upperleg", H::kLeftUpperLeg, 0},   {"upperleg01", H::kLeftUpperLeg, 0},
    {"thigh", H::kLeftUpperLeg, 0},      {"femur", H::kLeftUpperLeg, 0},
    {"leg", H::kLeftLowerLeg, 0},        {"lowerleg", H::kLeftLowerLeg, 0},
    {"lowerleg01", H::kLeftLowerLeg, 0}, {"shin", H::kLeftLowerLeg, 0},
    {"calf", H::kLeftLowerLeg, 0},       {"tibia", H::kLeftLowerLeg, 0},
    {"knee", H::kLeftLowerLeg, 1},       {"foot", H::kLeftFoot, 0},
    {"ankle", H::kLeftFoot, 1},
};

// Rig-wide prefixes carried by every joint name (after normalisation).
constexpr std::string_view kRigPrefixes[] = {"mixamorig", "bip001", "bip01", "jbip"};

// Side markers, whole words first so "leftarm" is not read as "l" + "eftarm".
struct SideMarker {
  std::string_view text;
  bool left;
  bool prefix;  // else suffix
};
constexpr SideMarker kSideMarkers[] = {
    {"left", true, true}, {"right", false, true}, {"left", true, false}, {"right", false, false},
    {"l", true, true},    {"r", false, true},     {"l", true, false},    {"r", false, false},
};

H right_of(H left_role) {
  const int offset = static_cast<int>(H::kRightShoulder) - static_cast<int>(H::kLeftShoulder);
  const bool leg = left_role >= H::kLeftUpperLeg;
  const int leg_offset = static_cast<int>(H::kRightUpperLeg) - static_cast<int>(H::kLeftUpperLeg);
  return static_cast<H>(static_cast<int>(left_role) + (leg ? leg_offset : offset));
}

// Lower case, without separators, namespace ("rig:Hips") or rig-wide prefix.
std::string normalise(std::string_view name) {
  if (const std::size_t colon = name.rfind(':'); colon != std::string_view::npos) {
    name.remove_prefix(colon + 1);
  }
  std::string out;
  out.reserve(name.size());
  for (const char c : name) {
    if (c == '.' || c == '_' || c == '-' || c == ':' || c == ' ' || c == '\t')
      continue;
    out += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  for (const std::string_view prefix : kRigPrefixes) {
    if (out.size() > prefix.size() && out.starts_with(prefix)) {
      out.erase(0, prefix.size());
      break;
    }
  }
  return out;
}

struct Match {
  H role;
  int rank;
};

std::optional<Match> match_name(std::string_view raw_name) {
  const std::string name = normalise(raw_name);
  for (const Alias& alias : kCentreAliases) {
    if (alias.stem == name)
      return Match{alias.role, alias.rank};
  }
  // VRoid marks the centre line with "C" ("J_Bip_C_Head"), as it marks sides with L / R.
  for (const Alias& alias : kCentreAliases) {
    if (name.size() == alias.stem.size() + 1 && name.front() == 'c' && name.ends_with(alias.stem)) {
      return Match{alias.role, alias.rank};
    }
  }
  for (const SideMarker& marker : kSideMarkers) {
    if (name.size() <= marker.text.size())
      continue;
    const std::string_view view(name);
    const bool has = marker.prefix ? view.starts_with(marker.text) : view.ends_with(marker.text);
    if (!has)
      continue;
    const std::string_view stem = marker.prefix ? view.substr(marker.text.size())
                                                : view.substr(0, view.size() - marker.text.size());
    for (const Alias& alias : kSidedAliases) {
      if (alias.stem == stem)
        return Match{marker.left ? alias.role : right_of(alias.role), alias.rank};
    }
  }
  return std::nullopt;
}

int depth_of(const Skeleton& skeleton, JointIndex joint) {
  int depth = 0;
  for (JointIndex j = skeleton.parent(joint); j != kNoJoint; j = skeleton.parent(j))
    ++depth;
  return depth;
}

JointIndex common_ancestor(const Skeleton& skeleton, JointIndex a, JointIndex b) {
  for (JointIndex j = a; j != kNoJoint; j = skeleton.parent(j)) {
    if (skeleton.is_ancestor_or_self(j, b))
      return j;
  }
  return kNoJoint;
}

// The child of `ancestor` on the path down to `joint`; kNoJoint if `joint` is not below it.
JointIndex child_towards(const Skeleton& skeleton, JointIndex ancestor, JointIndex joint) {
  for (JointIndex j = joint; j != kNoJoint; j = skeleton.parent(j)) {
    if (skeleton.parent(j) == ancestor)
      return j;
  }
  return kNoJoint;
}

}  // namespace

std::string_view canonical_name(HumanoidJoint joint) {
  return kCanonicalNames[static_cast<std::size_t>(joint)];
}

std::optional<HumanoidJoint> humanoid_joint_from_canonical_name(std::string_view name) {
  for (std::size_t i = 0; i < kCanonicalNames.size(); ++i) {
    if (kCanonicalNames[i] == name)
      return static_cast<HumanoidJoint>(i);
  }
  return std::nullopt;
}

Result<HumanoidMap> map_humanoid(const Skeleton& skeleton) {
  // The named candidate of each role: lowest rank, then nearest the root; a limb joint
  // must also lie below the joint already chosen for the role above it, so that a twist
  // or helper joint elsewhere in the rig cannot be taken (checked in the second pass).
  std::array<std::vector<std::pair<Match, JointIndex>>, kHumanoidJointCount> candidates;
  for (JointIndex j = 0; j < skeleton.joint_count(); ++j) {
    if (const std::optional<Match> match = match_name(skeleton.name(j))) {
      candidates[static_cast<int>(match->role)].push_back({*match, j});
    }
  }
  for (auto& list : candidates) {
    std::stable_sort(list.begin(), list.end(), [&skeleton](const auto& a, const auto& b) {
      if (a.first.rank != b.first.rank)
        return a.first.rank < b.first.rank;
      return depth_of(skeleton, a.second) < depth_of(skeleton, b.second);
    });
  }
  HumanoidMap map;
  map.joints.fill(kNoJoint);
  auto pick = [&](H role, JointIndex below) {
    for (const auto& [match, joint] : candidates[static_cast<int>(role)]) {
      if (below == kNoJoint || (joint != below && skeleton.is_ancestor_or_self(below, joint))) {
        map[role] = joint;
        return;
      }
    }
  };
  // Limbs, top down, each joint below the previous one.
  constexpr std::array<std::array<H, 3>, 4> kLimbs = {{
      {H::kLeftUpperArm, H::kLeftLowerArm, H::kLeftHand},
      {H::kRightUpperArm, H::kRightLowerArm, H::kRightHand},
      {H::kLeftUpperLeg, H::kLeftLowerLeg, H::kLeftFoot},
      {H::kRightUpperLeg, H::kRightLowerLeg, H::kRightFoot},
  }};
  for (const auto& limb : kLimbs) {
    JointIndex above = kNoJoint;
    for (const H role : limb) {
      pick(role, above);
      if (map[role] != kNoJoint)
        above = map[role];
    }
  }
  // A shoulder (clavicle) is a named joint above its upper arm.
  for (const auto& [shoulder, upper_arm] : {std::pair{H::kLeftShoulder, H::kLeftUpperArm},
                                            std::pair{H::kRightShoulder, H::kRightUpperArm}}) {
    for (const auto& [match, joint] : candidates[static_cast<int>(shoulder)]) {
      if (map[upper_arm] != kNoJoint && joint != map[upper_arm] &&
          skeleton.is_ancestor_or_self(joint, map[upper_arm])) {
        map[shoulder] = joint;
        break;
      }
    }
  }
  auto root_of_arm = [&map](H shoulder, H upper_arm) {
    return map[shoulder] != kNoJoint ? map[shoulder] : map[upper_arm];
  };
  const JointIndex left_arm = root_of_arm(H::kLeftShoulder, H::kLeftUpperArm);
  const JointIndex right_arm = root_of_arm(H::kRightShoulder, H::kRightUpperArm);

  // Chest: the nearest common ancestor of the two arms (what the shoulders hang from;
  // Spine3, spine01, thorax, upperChest, Spine2 in Mixamo). Named fallback without arms.
  if (left_arm != kNoJoint && right_arm != kNoJoint) {
    map[H::kChest] = common_ancestor(skeleton, skeleton.parent(left_arm), right_arm);
    // Some rigs (3ds Max Biped) hang the clavicles from the neck: a joint named as a
    // neck is not the chest, the chest is below it.
    const auto& necks = candidates[static_cast<int>(H::kNeck)];
    while (map[H::kChest] != kNoJoint && skeleton.parent(map[H::kChest]) != kNoJoint &&
           std::any_of(necks.begin(), necks.end(),
                       [&](const auto& neck) { return neck.second == map[H::kChest]; })) {
      map[H::kChest] = skeleton.parent(map[H::kChest]);
    }
  } else {
    pick(H::kChest, kNoJoint);
  }
  // Hips: the nearest common ancestor of the two upper legs and the chest (MakeHuman's
  // "root", not its pelvis.L / pelvis.R; Unreal's "pelvis", not its floor "root").
  const JointIndex left_leg = map[H::kLeftUpperLeg];
  const JointIndex right_leg = map[H::kRightUpperLeg];
  if (left_leg != kNoJoint && right_leg != kNoJoint) {
    JointIndex hips = common_ancestor(skeleton, skeleton.parent(left_leg), right_leg);
    if (hips != kNoJoint && map[H::kChest] != kNoJoint) {
      hips = common_ancestor(skeleton, hips, map[H::kChest]);
    }
    map[H::kHips] = hips;
  } else {
    pick(H::kHips, kNoJoint);
  }
  // Spine: the first joint above the hips on the way to the chest, if there is one
  // between them (Spine, spine05, lowerback).
  if (map[H::kHips] != kNoJoint && map[H::kChest] != kNoJoint) {
    const JointIndex spine = child_towards(skeleton, map[H::kHips], map[H::kChest]);
    map[H::kSpine] = spine == map[H::kChest] ? kNoJoint : spine;
    if (map[H::kChest] == map[H::kHips])
      map[H::kChest] = kNoJoint;
  } else {
    pick(H::kSpine, map[H::kHips]);
  }
  // Head, then the neck: the named neck joint nearest the chest, between chest and head.
  pick(H::kHead, map[H::kChest] != kNoJoint ? map[H::kChest] : map[H::kHips]);
  for (const auto& [match, joint] : candidates[static_cast<int>(H::kNeck)]) {
    const bool above_head = map[H::kHead] != kNoJoint && joint != map[H::kHead] &&
                            skeleton.is_ancestor_or_self(joint, map[H::kHead]);
    const bool below_chest =
        map[H::kChest] == kNoJoint || skeleton.is_ancestor_or_self(map[H::kChest], joint);
    if (above_head && below_chest && joint != map[H::kChest]) {
      map[H::kNeck] = joint;
      break;
    }
  }

  std::string missing;
  for (const H role : kRequired) {
    if (map[role] != kNoJoint)
      continue;
    missing += missing.empty() ? "" : ", ";
    missing += canonical_name(role);
  }
  if (!missing.empty()) {
    return make_error("humanoid mapping: no joint found for the required roles " + missing);
  }
  return map;
}

}  // namespace egoreach
