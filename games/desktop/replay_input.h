#pragma once
// A recorded motion (BVH) as the patient's input at the desktop (--desktop --motion): the
// recording plays on as the tracked body while the person at the desktop answers the
// detection question (Y / N or a click on the panel).

#include <memory>
#include <string>

#include "desktop/desktop_window.h"
#include "framework/input_source.h"
#include "framework/simulated_input.h"
#include "framework/simulated_subject.h"
#include "render/question_panel.h"

namespace egoreach::desktop {

class ReplayInput final : public games::InputSource {
 public:
  // Errors name the file (and line) or the joints it lacks. `window` and `panel` must
  // outlive the input.
  static Result<std::unique_ptr<ReplayInput>> create(DesktopWindow& window,
                                                     const render::QuestionPanel& panel,
                                                     const std::string& bvh_path,
                                                     const simulation::PatientProfile& profile);

  const Skeleton& skeleton() const override { return subject_->skeleton(); }
  const BodyModel& body() const { return subject_->body(); }
  void observe(const games::Scene& scene, const task::HandSample& displayed_hand,
               double time_s) override {
    replay_->observe(scene, displayed_hand, time_s);
  }
  void pose_at(double time_s, Pose& pose) override;
  std::optional<calibration::Answer> answer_question(double gain_db, double time_s) override;
  std::optional<games::FormAction> form_action(double time_s) override;

 private:
  ReplayInput(DesktopWindow& window, const render::QuestionPanel& panel)
      : window_(window), panel_(panel) {}

  DesktopWindow& window_;
  const render::QuestionPanel& panel_;
  std::unique_ptr<games::SimulatedSubject> subject_;
  std::unique_ptr<games::SimulatedPatientInput> replay_;
  DesktopInput frame_input_;
};

}  // namespace egoreach::desktop
