#pragma once
// The seated patient's full pose from what a headset tracks (SPEC section 3): the head pose
// and the two grips, and when present Vive trackers (elbows, chest, waist) and hand-tracking
// wrists. Analytic, allocation-free, the same every frame for the same devices except for
// the elbow's continuity term.
//
// What it assumes of a seated patient, in the order it solves:
// 1. Pelvis: on the chair, where the calibration pose has it, unless a waist tracker says
//    otherwise.
// 2. Trunk: the spine joints between the pelvis and the chest share one rotation evenly (a
//    still trunk that bends as a whole), the neck joints share the head's rotation relative
//    to the chest. The rotation turns about the pelvis's vertical by a share of the head's
//    turn (people turn the head more than the chest) and leans so that the head joint,
//    placed behind the eyes through the head mount, is met; what the lean cannot meet (a
//    slouch shortening the trunk) shifts the whole body. A chest tracker gives the chest's
//    rotation directly.
// 3. Shoulders: the clavicle turns with the arm (the scapulohumeral rhythm): it rises by
//    clavicle_elevation_per_rad and draws back by clavicle_retraction_per_rad per radian of
//    the upper arm's elevation from the trunk's down direction, from where it sits in the
//    calibration pose; when the wrist is beyond the arm's reach it turns towards the wrist
//    (the scapula protracts), up to max_reach_clavicle_rad. An elbow tracker places the
//    shoulder instead.
// 4. Arms: the wrist joint is where the grip's mount puts it (the controller-to-wrist
//    offset), with the grip's orientation; the elbow is on its swivel circle by the
//    comfort rule of elbow_swivel.h (or at an elbow tracker), through LimbIkSolver; the
//    clavicle and the arm are solved twice so that the rhythm sees the arm's elevation.
// 5. Everything else (legs, fingers) keeps the calibration pose.
// A device that is not valid this frame leaves its part where the previous frame had it.
// Units: metres, radians; frame: world (tracked_devices.h).

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "egoreach/core/ik/limb_ik.h"
#include "egoreach/core/ik/limb_pose.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/humanoid.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/core/tracking/elbow_swivel.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::tracking {

struct UpperBodySettings {
  float trunk_twist_share = 0.3f;  // of the head's turn about the pelvis's vertical
  // The scapulohumeral rhythm: clavicle angle per radian of upper-arm elevation.
  float clavicle_elevation_per_rad = 0.16f;
  float clavicle_retraction_per_rad = 0.07f;
  float max_reach_clavicle_rad = 0.26f;  // 15 degrees of protraction towards a far wrist
  SwivelParams swivel;
};

struct UpperBodyReport {
  bool head_tracked = false;
  std::array<bool, kHandCount> wrist_tracked{};
  // False when the wrist target is beyond what the arm reaches even with the clavicle
  // turned (the wrist then stops short by wrist_miss_m).
  std::array<bool, kHandCount> wrist_reached{};
  std::array<float, kHandCount> wrist_miss_m{};
};

class UpperBodySolver {
 public:
  // `skeleton` must outlive the solver. `calibration_pose`: the patient seated upright in the
  // calibration (hips on the chair, arms out or at the sides, thumbs forward); `mounts`: where the
  // devices sit on this skeleton (headset_model.h, as the calibration measured them). Fails when
  // the rig lacks a humanoid role, a chest joint or the calibration pose gives no body directions.
  static Result<UpperBodySolver> create(const Skeleton& skeleton, const Pose& calibration_pose,
                                        const HeadsetModel& mounts,
                                        const UpperBodySettings& settings = {});

  // The pose for one frame of devices into `pose` (sized for the skeleton). Allocation-free.
  const UpperBodyReport& solve(const TrackedDevices& devices, Pose& pose);
  // World transforms of the last solved pose.
  std::span<const RigidTransform> global() const { return global_; }
  // Forgets the previous frames: the next solve starts from the calibration pose.
  void reset();

  const Skeleton& skeleton() const { return *skeleton_; }
  const HumanoidMap& humanoid() const { return humanoid_; }

 private:
  struct Arm {
    JointIndex clavicle = kNoJoint;  // kNoJoint when the rig has none
    LimbChain chain;
    float upper_m = 0.0f;
    float lower_m = 0.0f;
    glm::vec3 hand_distal_local{0.0f};  // the hand's anatomical axes in the Hand joint's frame
    glm::vec3 hand_radial_local{0.0f};
    glm::vec3 hand_palmar_local{0.0f};
    glm::vec3 elbow_in_upper_m{0.0f};  // the elbow in the upper arm's frame
    float calibration_elevation_rad = 0.0f;
    float elevation_rad = 0.0f;  // last frame's
    glm::vec3 swivel_direction{0.0f};
    LimbIkSolver ik;
  };

  UpperBodySolver(const Skeleton& skeleton, const HumanoidMap& humanoid, const Pose& calibration,
                  const HeadsetModel& mounts, const UpperBodySettings& settings);
  void solve_trunk(const TrackedDevices& devices, Pose& pose);
  void set_trunk(glm::quat pelvis_delta, glm::quat lean_delta,
                 std::optional<glm::quat> measured_chest_delta, glm::quat head_delta, Pose& pose);
  void solve_arm(int side, const TrackedDevices& devices, Pose& pose);
  void place_clavicle(int side, float elevation_rad, Pose& pose);
  void extend_reach(int side, glm::vec3 wrist_m, Pose& pose);  // the clavicle towards the wrist
  void turn_clavicle(int side, glm::vec3 upper_arm_target_m, float max_angle_rad, Pose& pose);
  glm::quat chest_delta() const;

  const Skeleton* skeleton_;
  HumanoidMap humanoid_;
  HeadsetModel mounts_;
  UpperBodySettings settings_;
  Pose calibration_;
  std::vector<RigidTransform> calibration_global_;
  std::vector<RigidTransform> global_;
  Pose previous_;
  // The trunk, pelvis excluded: spine joints up to the chest, then neck joints, then the head.
  std::vector<JointIndex> spine_;
  std::vector<JointIndex> neck_;
  JointIndex hips_ = kNoJoint;
  JointIndex chest_ = kNoJoint;
  JointIndex head_ = kNoJoint;
  glm::vec3 up_calibration_{0.0f, 1.0f, 0.0f};       // the body's axes in the calibration pose
  glm::vec3 forward_calibration_{0.0f, 0.0f, 1.0f};  // (world)
  glm::vec3 left_calibration_{1.0f, 0.0f, 0.0f};
  std::array<Arm, kHandCount> arms_;
  UpperBodyReport report_;
};

}  // namespace egoreach::tracking
