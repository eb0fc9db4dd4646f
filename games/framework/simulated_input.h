#pragma once
// The simulated patient as an input source, behaving as a patient playing: when a new
// target becomes active it reaches for it (a minimum-jerk reach after its reaction time);
// when its hand has come to rest off the active target it corrects towards it by a fraction
// of the miss seen on the displayed hand (visual feedback). It adapts to the visuomotor
// gain as patients do: it keeps the ratio of the displayed hand's displacement to its own
// (felt, i.e. planned) displacement over the last movement, and scales what it plans by its
// inverse, so an amplified hand is moved less. Under a large gain the seen
// miss is the real one amplified, so a fixed fraction would overshoot ever more; like a
// patient growing careful, it halves the fraction whenever a correction left a miss no
// under half the one before (and starts afresh for each new target). It answers the
// detection question with its observer. A replayed recording just plays on.
// Units: seconds, metres; frame: world.

#include "egoreach/core/simulation/simulated_patient.h"
#include "framework/input_source.h"

namespace egoreach::games {

struct PatientBehaviour {
  double settle_s = 0.3;         // at rest this long after the last command: correct
  float correction_gain = 0.8f;  // fraction of the seen miss first corrected per submovement
};

class SimulatedPatientInput final : public InputSource {
 public:
  // `patient` must outlive this input.
  explicit SimulatedPatientInput(simulation::SimulatedPatient& patient,
                                 const PatientBehaviour& behaviour = {});

  const Skeleton& skeleton() const override { return patient_->skeleton(); }
  void observe(const Scene& scene, const task::HandSample& displayed_hand, double time_s) override;
  void pose_at(double time_s, Pose& pose) override { patient_->pose_at(time_s, pose); }
  std::optional<calibration::Answer> answer_question(double gain_db, double) override {
    return patient_->answer_detection(gain_db);
  }

  // Commands the patient could not carry out (too many submovements in progress).
  int refused_commands() const { return refused_; }

 private:
  simulation::SimulatedPatient* patient_;
  PatientBehaviour behaviour_;
  int seen_serial_ = -1;
  double last_command_s_ = 0.0;
  float correction_gain_ = 0.8f;
  float last_miss_m_ = 0.0f;       // the seen miss when the last correction was commanded
  float visuomotor_scale_ = 1.0f;  // seen displacement / felt displacement
  glm::vec3 seen_from_m_{0.0f};    // displayed palm when the last command was given
  glm::vec3 felt_from_m_{0.0f};    // planned palm then
  int refused_ = 0;
};

}  // namespace egoreach::games
