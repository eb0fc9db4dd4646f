#pragma once
// Everything a headless session needs about its simulated patient, owned together so the
// addresses the pipeline and the patient keep stay valid: the skeleton (the default
// humanoid, or a BVH recording's), the body model built for it, and the patient.
// Metres, seconds.

#include <memory>
#include <string>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/result.h"
#include "egoreach/core/simulation/body_dimensions.h"
#include "egoreach/core/simulation/patient_profile.h"
#include "egoreach/core/simulation/simulated_patient.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach::games {

class SimulatedSubject {
 public:
  // The synthetic patient on the default humanoid of this standing height, seated.
  static Result<std::unique_ptr<SimulatedSubject>> synthetic(
      float height_m, const simulation::PatientProfile& profile);
  // The synthetic patient on the humanoid of these measured dimensions.
  static Result<std::unique_ptr<SimulatedSubject>> synthetic(
      const simulation::BodyDimensions& body, const simulation::PatientProfile& profile);
  // A BVH recording replayed as the tracked motion; the body is built from its first frame.
  // Errors name the file (and line) or the missing joints.
  static Result<std::unique_ptr<SimulatedSubject>> replay(
      const std::string& bvh_path, const simulation::PatientProfile& profile);

  SimulatedSubject(const SimulatedSubject&) = delete;
  SimulatedSubject& operator=(const SimulatedSubject&) = delete;

  const Skeleton& skeleton() const { return patient_->skeleton(); }
  const BodyModel& body() const { return body_; }
  simulation::SimulatedPatient& patient() { return *patient_; }
  bool is_replay() const { return patient_->is_replay(); }

 private:
  SimulatedSubject() = default;
  Skeleton skeleton_;                  // synthetic only
  Pose seated_pose_;                   // synthetic only
  std::unique_ptr<BvhMotion> motion_;  // replay only
  BodyModel body_;
  std::unique_ptr<simulation::SimulatedPatient> patient_;
};

}  // namespace egoreach::games
