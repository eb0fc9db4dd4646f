#include "framework/simulated_input.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace egoreach::games {

SimulatedPatientInput::SimulatedPatientInput(simulation::SimulatedPatient& patient,
                                             const PatientBehaviour& behaviour)
    : patient_(&patient), behaviour_(behaviour) {}

void SimulatedPatientInput::observe(const Scene& scene, const task::HandSample& displayed_hand,
                                    double time_s) {
  if (patient_->is_replay())
    return;
  const SceneTarget* target = scene.active_target();
  if (target == nullptr)
    return;
  const glm::vec3 seen = displayed_hand.palm_world_m;
  const glm::vec3 felt = patient_->planned_palm_world_m(time_s);
  // Learns the gain from a movement that has ended and was long enough to judge.
  const auto learn = [&] {
    const float felt_m = glm::length(felt - felt_from_m_);
    if (felt_m > 0.05f)
      visuomotor_scale_ = std::clamp(glm::length(seen - seen_from_m_) / felt_m, 0.1f, 10.0f);
  };
  const auto command = [&] {
    last_command_s_ = time_s;
    seen_from_m_ = seen;
    felt_from_m_ = felt;
  };
  if (scene.activation_serial != seen_serial_) {
    if (!patient_->moving(time_s))
      learn();
    seen_serial_ = scene.activation_serial;
    command();
    correction_gain_ = behaviour_.correction_gain;
    last_miss_m_ = 0.0f;
    const glm::vec3 aim = felt + (target->position_world_m - seen) / visuomotor_scale_;
    if (!patient_->reach_to(aim, time_s).ok())
      ++refused_;
    return;
  }
  if (target->state == TargetState::kHeld || patient_->moving(time_s) ||
      time_s - last_command_s_ <= behaviour_.settle_s)
    return;
  learn();
  const glm::vec3 miss = (target->position_world_m - seen) / visuomotor_scale_;
  const float miss_m = glm::length(miss);
  if (last_miss_m_ > 0.0f && miss_m > 0.5f * last_miss_m_)
    correction_gain_ *= 0.5f;
  last_miss_m_ = miss_m;
  command();
  if (!patient_->correct_by(correction_gain_ * miss, time_s).ok())
    ++refused_;
}

}  // namespace egoreach::games
