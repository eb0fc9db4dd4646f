#include "desktop/replay_input.h"

#include "desktop/desktop_answers.h"

namespace egoreach::desktop {

Result<std::unique_ptr<ReplayInput>> ReplayInput::create(
    DesktopWindow& window, const render::QuestionPanel& panel, const std::string& bvh_path,
    const simulation::PatientProfile& profile) {
  auto subject = games::SimulatedSubject::replay(bvh_path, profile);
  if (!subject)
    return Error{subject.error()};
  std::unique_ptr<ReplayInput> in(new ReplayInput(window, panel));
  in->subject_ = std::move(subject).value();
  in->replay_ = std::make_unique<games::SimulatedPatientInput>(in->subject_->patient());
  return in;
}

void ReplayInput::pose_at(double time_s, Pose& pose) {
  frame_input_ = window_.take_input();
  replay_->pose_at(time_s, pose);
}

std::optional<calibration::Answer> ReplayInput::answer_question(double, double) {
  return desktop_answer(frame_input_, window_, panel_);
}

std::optional<games::FormAction> ReplayInput::form_action(double) {
  return desktop_form_action(frame_input_, window_, panel_);
}

}  // namespace egoreach::desktop
