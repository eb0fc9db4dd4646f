#include "framework/simulated_subject.h"

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"

namespace egoreach::games {

Result<std::unique_ptr<SimulatedSubject>> SimulatedSubject::synthetic(
    float height_m, const simulation::PatientProfile& profile) {
  if (!(height_m > 0.5f && height_m < 2.5f))
    return make_error("simulated patient: height " + std::to_string(height_m) +
                      " m is outside [0.5, 2.5] m");
  return synthetic(simulation::proportional_body_dimensions(height_m), profile);
}

Result<std::unique_ptr<SimulatedSubject>> SimulatedSubject::synthetic(
    const simulation::BodyDimensions& body_dimensions, const simulation::PatientProfile& profile) {
  if (Status s = simulation::check_body_dimensions(body_dimensions); !s)
    return make_error("simulated patient: " + s.error());
  std::unique_ptr<SimulatedSubject> s(new SimulatedSubject());
  s->skeleton_ = simulation::make_humanoid(body_dimensions);
  s->seated_pose_ = simulation::make_seated_pose(s->skeleton_);
  auto body = build_body_from_proportions(s->skeleton_, s->seated_pose_);
  if (!body)
    return Error{body.error()};
  s->body_ = std::move(body).value();
  auto patient =
      simulation::SimulatedPatient::synthetic(s->skeleton_, s->seated_pose_, s->body_, profile);
  if (!patient)
    return Error{patient.error()};
  s->patient_ = std::make_unique<simulation::SimulatedPatient>(std::move(patient).value());
  return s;
}

Result<std::unique_ptr<SimulatedSubject>> SimulatedSubject::replay(
    const std::string& bvh_path, const simulation::PatientProfile& profile) {
  auto motion = read_bvh_file(bvh_path);
  if (!motion)
    return Error{motion.error()};
  std::unique_ptr<SimulatedSubject> s(new SimulatedSubject());
  s->motion_ = std::make_unique<BvhMotion>(std::move(motion).value());
  if (s->motion_->frame_count < 1)
    return make_error(bvh_path + ": the recording has no frames");
  auto body = build_body_from_proportions(s->motion_->skeleton, s->motion_->pose_at(0));
  if (!body)
    return make_error(bvh_path + ": " + body.error());
  s->body_ = std::move(body).value();
  auto patient = simulation::SimulatedPatient::replay(*s->motion_, profile);
  if (!patient)
    return make_error(bvh_path + ": " + patient.error());
  s->patient_ = std::make_unique<simulation::SimulatedPatient>(std::move(patient).value());
  return s;
}

}  // namespace egoreach::games
