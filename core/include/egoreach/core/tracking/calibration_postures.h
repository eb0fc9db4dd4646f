#pragma once
// The in-headset calibration's postures (headset_calibration.h) performed by a body whose
// truth is known: the simulated runtime's scripted patient, `egoreach-cli track` (the grip
// postures from a recording's first frame) and the tests. From a reference pose in which
// the body sits upright with its arms hanging, thumbs forward (or out to the sides, palms
// down), each posture is a pose at t seconds after it began:
// - upright: the arms hanging (turned down from the reference if they were out);
// - arms out: each arm turned at the shoulder straight out to its side;
// - touch the left / right shoulder: the opposite hand's grip laid palm down on top of the
//   shoulder, palm_above_shoulder_m above the joint, the fingers pointing out over it (the
//   arm by limb IK), the other arm hanging;
// - turn the wrists: the arms as in the reference, both hands circling at the wrist,
//   flexion and extension of wrist_flexion_rad and deviation of wrist_deviation_rad, one
//   circle per kWristCirclePeriodS;
// - bend the elbows: the upper arms as in the reference, both elbows bending from the
//   reference by up to elbow_bend_rad and back (the hand towards the thumb: forward and up
//   from arms hanging), once per kElbowBendPeriodS.
// The movements start from the reference's arms rather than hanging ones because the
// reference is where the mounts read the hand's axes (headset_model.h): a recording's first
// frame, whose wrist need not be as straight as when the arms hang.
// The devices are derived with `held`, the mounts as the patient wears them (a grip held
// off the default: grip_offset.h).
// Units: metres, radians, seconds; frame: world.

#include <array>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/humanoid.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/core/tracking/headset_calibration.h"
#include "egoreach/core/tracking/headset_model.h"

namespace egoreach::tracking {

enum class CalibrationPosture : int {
  kUpright,
  kArmsOut,
  kTouchLeftShoulder,
  kTouchRightShoulder,
  kTurnWrists,
  kBendElbows,
};
inline constexpr int kCalibrationPostureCount = 6;
// "upright", "arms out", "touch the left shoulder", "touch the right shoulder", "turn the
// wrists", "bend the elbows": the names errors use.
const char* calibration_posture_name(CalibrationPosture posture);
// The posture's samples in `samples`.
std::vector<TrackedDevices>& posture_samples(CalibrationSamples& samples,
                                             CalibrationPosture posture);

inline constexpr double kWristCirclePeriodS = 2.0;
inline constexpr double kElbowBendPeriodS = 2.5;

struct PostureMotion {
  float wrist_flexion_rad = 0.4363f;    // 25 degrees each way
  float wrist_deviation_rad = 0.2618f;  // 15 degrees each way
  float elbow_bend_rad = 1.5708f;       // 90 degrees
  std::array<float, kHandCount> palm_above_shoulder_m{kShoulderBelowPalmM, kShoulderBelowPalmM};
};

class PosturePerformer {
 public:
  // `skeleton` must outlive the performer. Fails when the rig lacks a humanoid role or the
  // reference pose gives no body or hand directions.
  static Result<PosturePerformer> create(const Skeleton& skeleton, const Pose& reference,
                                         const HeadsetModel& held,
                                         const PostureMotion& motion = {});

  // The body in `posture` t_s after it began, into `pose`. Fails only for a touch the arm
  // cannot reach.
  Status pose_at(CalibrationPosture posture, double t_s, Pose& pose);
  // What the headset reports for `pose`.
  TrackedDevices devices_of(const Pose& pose);
  // `frames` samples of one posture at `rate_hz`, from its start.
  Result<std::vector<TrackedDevices>> perform(CalibrationPosture posture, int frames,
                                              double rate_hz);
  // The samples of every posture, `frames` per posture at `rate_hz`.
  Result<CalibrationSamples> perform_all(int frames, double rate_hz);

 private:
  PosturePerformer(const Skeleton& skeleton, HumanoidMap humanoid, const HeadsetModel& held,
                   const PostureMotion& motion);
  void turn_arm(int side, glm::vec3 direction, Pose& pose);

  // Each hand in the reference pose: its anatomical axes (world) and the forearm's and
  // hand's global rotations.
  struct HangingArm {
    glm::vec3 distal{0.0f};
    glm::vec3 radial{0.0f};
    glm::vec3 palmar{0.0f};
    glm::quat forearm_rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::quat hand_rotation{1.0f, 0.0f, 0.0f, 0.0f};
  };

  const Skeleton* skeleton_;
  HumanoidMap humanoid_;
  std::array<HangingArm, kHandCount> arms_{};
  HeadsetModel held_;
  PostureMotion motion_;
  Pose reference_;
  Pose hanging_;  // the reference with both arms hanging
  std::vector<RigidTransform> global_;
  glm::vec3 up_{0.0f, 1.0f, 0.0f};
  glm::vec3 left_{1.0f, 0.0f, 0.0f};
  glm::vec3 forward_{0.0f, 0.0f, 1.0f};
};

}  // namespace egoreach::tracking
