#include "egoreach/core/tracking/headset_calibration.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "body_axes.h"
#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"

namespace egoreach::tracking {
namespace {

// Drillis & Contini's fractions of the stature (default_humanoid.h).
constexpr float kArmPerStature = 0.186f + 0.146f;  // shoulder to wrist
constexpr float kUpperArmShare = 0.186f / kArmPerStature;
constexpr float kShoulderHeight = 0.818f;  // the upper-arm joint, standing
constexpr float kHipHeight = 0.53f;
constexpr float kChestAboveHips = 0.18f;
constexpr float kHeadAboveNeck = 0.05f;
constexpr float kClavicleRootSide = 0.03f;
constexpr float kClavicleRootUp = 0.10f;
constexpr float kHandLength = 0.108f;

// A posture summarised: median positions, mean orientations.
struct HeldPose {
  glm::vec3 position_m{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
};

float median(std::vector<float>& values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5f * (values[n / 2 - 1] + values[n / 2]);
}

// The held pose of one device over a posture's samples, or nullopt when no sample has it.
std::optional<HeldPose> hold(
    const std::vector<TrackedDevices>& samples,
    const std::function<const DevicePose&(const TrackedDevices&)>& device) {
  std::vector<float> x, y, z;
  glm::quat sum(0.0f, 0.0f, 0.0f, 0.0f);
  glm::quat first(0.0f, 0.0f, 0.0f, 0.0f);
  for (const TrackedDevices& sample : samples) {
    const DevicePose& pose = device(sample);
    if (!pose.valid)
      continue;
    if (x.empty())
      first = pose.orientation;
    x.push_back(pose.position_m.x);
    y.push_back(pose.position_m.y);
    z.push_back(pose.position_m.z);
    // q and -q are one rotation: add each on the first one's side.
    sum += glm::dot(first, pose.orientation) < 0.0f ? -pose.orientation : pose.orientation;
  }
  if (x.empty())
    return std::nullopt;
  return HeldPose{{median(x), median(y), median(z)}, glm::normalize(sum)};
}

std::string format_m(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m", static_cast<double>(value));
  return text;
}

Error posture_error(const char* posture, const std::string& what) {
  return make_error(std::string("calibration, ") + posture + ": " + what);
}

glm::vec3 wrist_of(const HeldPose& grip, const GripOffset& offset) {
  return grip.position_m + grip.orientation * offset.wrist_in_grip_m;
}

}  // namespace

Result<HeadsetCalibration> calibrate_in_headset(const CalibrationSamples& samples,
                                                const HeadsetOptions& options) {
  const HeadsetGeometry& geometry = options.geometry;
  const auto head = [](const TrackedDevices& d) -> const DevicePose& { return d.head; };
  const auto grip = [](int side) {
    return [side](const TrackedDevices& d) -> const DevicePose& { return d.grip[side]; };
  };

  // Upright: the eyes, the facing, the floor below.
  const std::optional<HeldPose> eyes = hold(samples.upright, head);
  if (!eyes)
    return posture_error("upright", "no sample with the headset tracked");
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const glm::vec3 view = eyes->orientation * glm::vec3(0.0f, 0.0f, -1.0f);
  const glm::vec3 level_view = view - glm::dot(view, up) * up;
  if (glm::length(level_view) < 0.5f)
    return posture_error("upright", "the headset looks up or down: look straight ahead");
  const glm::vec3 forward = glm::normalize(level_view);
  const glm::vec3 left = glm::cross(up, forward);
  const float eye_height_m = eyes->position_m.y;
  if (!(eye_height_m >= 0.8f && eye_height_m <= 2.0f)) {
    return posture_error("upright",
                         "the eyes are " + format_m(eye_height_m) +
                             " above the floor, not 0.8 to 2 m: is the floor level set?");
  }

  // The touches: each shoulder below the opposite palm.
  std::array<glm::vec3, kHandCount> shoulder_m{};
  for (const auto& [side, touching, posture] :
       {std::tuple{kLeft, kRight, "touch the left shoulder"},
        std::tuple{kRight, kLeft, "touch the right shoulder"}}) {
    const std::optional<HeldPose> palm = hold(
        side == kLeft ? samples.touch_left_shoulder : samples.touch_right_shoulder, grip(touching));
    if (!palm) {
      return posture_error(posture, std::string("no sample with the ") +
                                        (touching == kLeft ? "left" : "right") +
                                        " controller tracked");
    }
    shoulder_m[side] = palm->position_m - kShoulderBelowPalmM * up;
    if (!(shoulder_m[side].y < eye_height_m - 0.05f))
      return posture_error(posture, "the shoulder is not below the eyes: lay the palm on it");
  }
  const float shoulder_width_m = glm::distance(shoulder_m[kLeft], shoulder_m[kRight]);
  if (!(shoulder_width_m >= 0.2f && shoulder_width_m <= 0.6f)) {
    return posture_error("touch each shoulder", "the shoulders are " + format_m(shoulder_width_m) +
                                                    " apart, not 0.2 to 0.6 m");
  }
  if (glm::dot(shoulder_m[kLeft] - shoulder_m[kRight], left) <= 0.0f)
    return posture_error("touch each shoulder", "the left shoulder is on the right: swap hands");

  // The two movements: each hand's controller-to-wrist offset.
  std::array<GripOffset, kHandCount> grips{};
  for (const int side : {kLeft, kRight}) {
    auto offset = measure_grip_offset(grip_samples(samples.turn_wrists, side),
                                      grip_samples(samples.bend_elbows, side), side);
    if (!offset)
      return Error{offset.error()};
    grips[side] = offset.value();
  }

  // Arms out: the arm lengths and the span.
  std::array<glm::vec3, kHandCount> wrist_m{};
  for (const int side : {kLeft, kRight}) {
    const std::optional<HeldPose> held = hold(samples.arms_out, grip(side));
    if (!held) {
      return posture_error("arms out", std::string("no sample with the ") +
                                           (side == kLeft ? "left" : "right") +
                                           " controller tracked");
    }
    wrist_m[side] = wrist_of(*held, grips[side]);
  }
  const float span_m = glm::distance(wrist_m[kLeft], wrist_m[kRight]);
  if (!(span_m > shoulder_width_m + 0.4f)) {
    return posture_error("arms out", "the wrists are " + format_m(span_m) +
                                         " apart, hardly more than the shoulders: hold both "
                                         "arms straight out to the sides");
  }
  BodyProportions proportions;
  proportions.eye_height_m = eye_height_m;
  proportions.shoulder_width_m = shoulder_width_m;
  for (const int side : {kLeft, kRight}) {
    proportions.measured_arm_m[side] = glm::distance(shoulder_m[side], wrist_m[side]);
  }
  const float arm_m =
      std::max(proportions.measured_arm_m[kLeft], proportions.measured_arm_m[kRight]);
  if (!(arm_m >= 0.35f && arm_m <= 1.0f))
    return posture_error("arms out", "the arms are " + format_m(arm_m) + " long, not 0.35 to 1 m");
  proportions.stature_m = arm_m / kArmPerStature;
  proportions.upper_arm_m = kUpperArmShare * arm_m;
  proportions.forearm_m = arm_m - proportions.upper_arm_m;

  // The skeleton, built in the body's frame (left +X, up +Y, forward +Z, origin at the
  // hips), the hips on the seat below the shoulders.
  const float h = proportions.stature_m;
  const glm::vec3 shoulder_mid_m = 0.5f * (shoulder_m[kLeft] + shoulder_m[kRight]);
  const glm::vec3 hips_m = shoulder_mid_m - (kShoulderHeight - kHipHeight) * h * up;
  const glm::quat facing = detail::rotation_from_axes(left, up, forward);
  const auto in_body = [&](glm::vec3 world_m) {
    return glm::conjugate(facing) * (world_m - hips_m);
  };
  const glm::vec3 head_joint_m =
      eyes->position_m - geometry.eye_forward_m * forward - geometry.eye_up_m * up;

  HeadsetCalibration out;
  Skeleton& s = out.skeleton;
  const glm::vec3 chest_b(0.0f, kChestAboveHips * h, 0.0f);
  const JointIndex hips = s.add_joint("Hips", kNoJoint, {0.0f, kHipHeight * h, 0.0f});
  const JointIndex spine = s.add_joint("Spine", hips, {0.0f, 0.06f * h, 0.0f});
  const JointIndex chest = s.add_joint("Chest", spine, {0.0f, 0.12f * h, 0.0f});
  const glm::vec3 head_offset(0.0f, kHeadAboveNeck * h, 0.0f);
  const JointIndex neck = s.add_joint("Neck", chest, in_body(head_joint_m) - chest_b - head_offset);
  s.add_joint("Head", neck, head_offset);
  for (const int side : {kLeft, kRight}) {
    const float x = side == kLeft ? 1.0f : -1.0f;  // +X is the patient's left
    const std::string prefix = side == kLeft ? "Left" : "Right";
    const glm::vec3 root(x * kClavicleRootSide * h, kClavicleRootUp * h, 0.0f);
    const JointIndex clavicle = s.add_joint(prefix + "Shoulder", chest, root);
    const JointIndex upper =
        s.add_joint(prefix + "UpperArm", clavicle, in_body(shoulder_m[side]) - chest_b - root);
    const JointIndex lower =
        s.add_joint(prefix + "LowerArm", upper, {0.0f, -proportions.upper_arm_m, 0.0f});
    const JointIndex hand =
        s.add_joint(prefix + "Hand", lower, {0.0f, -proportions.forearm_m, 0.0f});
    s.set_end_site(hand, {0.0f, -kHandLength * h, 0.0f});
  }
  const Skeleton legs = simulation::make_default_humanoid(h);
  for (const char* prefix : {"Left", "Right"}) {
    JointIndex parent = hips;
    for (const char* part : {"UpperLeg", "LowerLeg", "Foot"}) {
      const std::string name = std::string(prefix) + part;
      const JointIndex from = legs.find(name);
      parent = s.add_joint(name, parent, legs.rest_offset_m(from));
      if (legs.end_site_m(from))
        s.set_end_site(parent, *legs.end_site_m(from));
    }
  }

  out.grips = grips;
  out.calibration_pose = simulation::make_seated_pose(s);
  out.calibration_pose.local_translations_m[hips] = hips_m;
  out.calibration_pose.local_rotations[hips] = facing;
  out.proportions = proportions;

  // The head mount reads the body's directions from the skeleton, whose up leans with the
  // head's place in front of the hips: move the neck until the mount puts the eyes where
  // they were measured (each pass shrinks the miss by the lean, a tenth).
  std::vector<RigidTransform> global(s.joint_count());
  for (int pass = 0;; ++pass) {
    auto mounts = make_headset_model(s, out.calibration_pose, options);
    if (!mounts)
      return Error{mounts.error()};
    out.mounts = std::move(mounts).value();
    compute_global_transforms(s, out.calibration_pose, global);
    const glm::vec3 miss_m = eyes->position_m - mounted_pose(out.mounts.head, global).position_m;
    if (glm::length(miss_m) < 1e-5f || pass == 5)
      break;
    s.set_rest_offset_m(neck, s.rest_offset_m(neck) + glm::conjugate(facing) * miss_m);
    out.calibration_pose.local_translations_m[neck] = s.rest_offset_m(neck);
  }
  if (Status mounted = mount_grips(s, out.calibration_pose, grips, out.mounts); !mounted)
    return Error{mounted.error()};
  auto body = build_body_from_proportions(s, out.calibration_pose);
  if (!body)
    return Error{body.error()};
  out.body = std::move(body).value();
  return out;
}

}  // namespace egoreach::tracking
