#pragma once
// A seeded simulated patient for headless sessions and tests. It produces the tracked pose
// frame by frame, either
// - replaying a BVH recording (pose_at picks the frame at the requested time, holding the
//   last one), or
// - synthesising it: the seated posture, with the reaching arm driven by the analytic limb
//   IK (the hand kept in its seated pose relative to the forearm) towards a palm-centre trajectory
//   made of minimum-jerk submovements (a primary reach and an overlapping corrective one, with
//   end-point noise), slower, later and shorter on the affected side; when a target lies beyond the
//   arm's (reduced) reach the trunk leans forward, up to max_trunk_lean_rad, with the reach's
//   timing (trunk compensation).
// It answers the detection question through calibration::SimulatedObserver.
// Per-frame pose_at() allocates nothing; setup does. Time in seconds, non-decreasing, on
// the caller's clock; positions world-frame metres.

#include <array>
#include <optional>
#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/calibration/seeded_rng.h"
#include "egoreach/core/calibration/simulated_observer.h"
#include "egoreach/core/ik/limb_ik.h"
#include "egoreach/core/ik/limb_pose.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/result.h"
#include "egoreach/core/simulation/patient_profile.h"
#include "egoreach/core/skeleton/pose.h"

namespace egoreach::simulation {

// One minimum-jerk submovement of the palm centre: x(t) = displacement * s(tau), tau =
// (t - start) / duration, s = 10 tau^3 - 15 tau^4 + 6 tau^5 clamped to [0, 1].
struct Submovement {
  double start_s = 0.0;
  double duration_s = 1.0;
  glm::vec3 displacement_m{0.0f};
};

class SimulatedPatient {
 public:
  // Synthetic model on `skeleton` (a humanoid, e.g. make_default_humanoid) seated in
  // `seated_pose`, with `body` built for it. skeleton and body must outlive the patient.
  static Result<SimulatedPatient> synthetic(const Skeleton& skeleton, const Pose& seated_pose,
                                            const BodyModel& body, const PatientProfile& profile);
  // Replays `motion` (which must outlive the patient); reaches cannot be commanded.
  static Result<SimulatedPatient> replay(const BvhMotion& motion, const PatientProfile& profile);

  bool is_replay() const { return motion_ != nullptr; }
  const Skeleton& skeleton() const { return *skeleton_; }
  Effector hand() const;
  bool hand_is_affected() const;

  // Plans a reach of the palm centre to target_world_m, seen at time_s: it starts after the
  // reaction time. Superposes on a reach still in progress. Errors in replay mode, or when
  // more than kMaxSubmovements would be in progress.
  Status reach_to(glm::vec3 target_world_m, double time_s);
  // A corrective submovement by displacement_m starting at time_s (feedback from the game,
  // e.g. the displayed hand missed the target by -displacement).
  Status correct_by(glm::vec3 displacement_m, double time_s);

  // The tracked local pose at time_s; `pose` sized for skeleton(). Allocation-free.
  void pose_at(double time_s, Pose& pose);
  // The planned palm centre (without tracking noise, before the reach limit) at time_s.
  glm::vec3 planned_palm_world_m(double time_s) const;
  // True while a planned submovement or trunk lean is still under way at time_s.
  bool moving(double time_s) const;
  // The reaching arm's reach (shoulder to palm): reduced on the affected side.
  float reach_limit_m() const { return reach_limit_m_; }
  float arm_length_m() const { return arm_length_m_; }

  // The answer to the detection question after a trial at gain_db (signed).
  calibration::Answer answer_detection(double gain_db);
  // P(no) this patient answers with at gain_db.
  double probability_no(double gain_db) const;

  static constexpr int kMaxSubmovements = 16;

 private:
  SimulatedPatient(const PatientProfile& profile);
  double gaussian();
  double lean_at(double time_s) const;
  void fold_finished(double time_s);

  PatientProfile profile_;
  calibration::SeededRng rng_;
  calibration::SimulatedObserver amplification_observer_;
  calibration::SimulatedObserver hindrance_observer_;
  const BvhMotion* motion_ = nullptr;
  const Skeleton* skeleton_ = nullptr;

  // Synthetic model, set up once.
  Pose seated_pose_;
  std::vector<RigidTransform> global_;
  LimbChain chain_;
  JointIndex lean_joint_ = kNoJoint;  // the Spine: the trunk bends above the pelvis
  glm::vec3 lean_axis_parent_{1.0f, 0.0f, 0.0f};
  glm::vec3 rest_elbow_to_wrist_m_{0.0f};                  // world, seated pose
  glm::vec3 rest_elbow_to_palm_m_{0.0f};                   // world, seated pose
  glm::quat hand_rotation_world_{1.0f, 0.0f, 0.0f, 0.0f};  // seated pose
  glm::vec3 elbow_direction_world_{0.0f, -1.0f, 0.0f};
  glm::vec3 rest_shoulder_world_m_{0.0f};
  float trunk_height_m_ = 0.5f;            // lean joint to shoulder
  float upper_m_ = 0.0f, lower_m_ = 0.0f;  // shoulder -> elbow, elbow -> palm
  float arm_length_m_ = 0.0f, reach_limit_m_ = 0.0f;
  LimbIkSolver solver_;
  glm::vec3 base_palm_world_m_{0.0f};  // palm at rest plus every folded submovement
  std::array<Submovement, kMaxSubmovements> submovements_{};
  int submovement_count_ = 0;
  double lean_from_rad_ = 0.0, lean_to_rad_ = 0.0;
  double lean_start_s_ = 0.0, lean_duration_s_ = 1.0;
};

}  // namespace egoreach::simulation
