#include "xr/headset_input.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"

namespace egoreach::xr {

HeadsetInput::HeadsetInput(HeadsetSession& session, const render::QuestionPanel& panel, int hand)
    : session_(session), panel_(panel), hand_(hand) {}

Result<std::unique_ptr<HeadsetInput>> HeadsetInput::create(HeadsetSession& session,
                                                           const render::QuestionPanel& panel,
                                                           float height_m, task::Handedness hand) {
  if (!(height_m >= 0.5f && height_m <= 2.5f))
    return make_error("headset: the patient's height " + std::to_string(height_m) +
                      " m is outside [0.5, 2.5] m");
  std::unique_ptr<HeadsetInput> in(new HeadsetInput(
      session, panel, hand == task::Handedness::kLeft ? tracking::kLeft : tracking::kRight));
  in->skeleton_ = simulation::make_default_humanoid(height_m);
  in->seated_ = simulation::make_seated_pose(in->skeleton_);
  auto body = build_body_from_proportions(in->skeleton_, in->seated_);
  if (!body)
    return Error{"headset: " + body.error()};
  in->body_ = std::move(body).value();
  tracking::HeadsetOptions options;
  options.trackers.fill(true);  // mounts for whichever trackers the runtime reports
  options.hand_tracking = true;
  auto mounts = tracking::make_headset_model(in->skeleton_, in->seated_, options);
  if (!mounts)
    return Error{"headset: " + mounts.error()};
  in->mounts_ = std::move(mounts).value();
  in->calibration_pose_ = in->seated_;
  return in;
}

Result<std::unique_ptr<HeadsetInput>> HeadsetInput::create(
    HeadsetSession& session, const render::QuestionPanel& panel,
    const tracking::HeadsetCalibration& calibration, task::Handedness hand) {
  std::unique_ptr<HeadsetInput> in(new HeadsetInput(
      session, panel, hand == task::Handedness::kLeft ? tracking::kLeft : tracking::kRight));
  in->skeleton_ = calibration.skeleton;
  in->seated_ = calibration.calibration_pose;
  in->body_ = calibration.body;
  in->mounts_ = calibration.mounts;
  in->calibration_pose_ = calibration.calibration_pose;
  // Seated already, where the calibration saw the patient.
  auto solver =
      tracking::UpperBodySolver::create(in->skeleton_, in->calibration_pose_, in->mounts_);
  if (!solver)
    return Error{"headset: " + solver.error()};
  in->solver_.emplace(std::move(solver).value());
  return in;
}

Status HeadsetInput::seat_patient(const tracking::DevicePose& head) {
  // Where the seated pose at the origin has its eyes and which way it faces (+Z).
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton_.joint_count()));
  compute_global_transforms(skeleton_, seated_, global);
  const tracking::DevicePose eyes = tracking::mounted_pose(mounts_.head, global);
  // The headset's view direction (-Z), flattened: the patient faces it.
  glm::vec3 ahead = head.orientation * glm::vec3(0.0f, 0.0f, -1.0f);
  ahead.y = 0.0f;
  const float yaw = glm::length(ahead) > 1e-3f ? std::atan2(ahead.x, ahead.z) : 0.0f;
  const glm::quat turn = glm::angleAxis(yaw, glm::vec3(0.0f, 1.0f, 0.0f));
  const glm::vec3 shift = head.position_m - turn * eyes.position_m;
  calibration_pose_ = seated_;
  const JointIndex root = 0;
  calibration_pose_.local_rotations[root] = turn * seated_.local_rotations[root];
  calibration_pose_.local_translations_m[root] = turn * seated_.local_translations_m[root] + shift;
  auto solver = tracking::UpperBodySolver::create(skeleton_, calibration_pose_, mounts_);
  if (!solver)
    return Error{"headset: " + solver.error()};
  solver_.emplace(std::move(solver).value());
  return {};
}

void HeadsetInput::observe(const games::Scene& scene, const task::HandSample& displayed_hand,
                           double) {
  if (!session_.has_simulated_patient())
    return;
  PatientScene s;
  s.reaching_hand = hand_;
  if (const games::SceneTarget* target = scene.active_target()) {
    s.target_active = true;
    s.target_world_m = target->position_world_m;
    s.target_radius_m = target->radius_m;
    s.target_on_body = target->on_body;
    s.target_held = target->state == games::TargetState::kHeld;
  }
  s.target_serial = static_cast<std::uint32_t>(scene.activation_serial);
  s.displayed_palm_world_m = displayed_hand.palm_world_m;
  s.question_active = !scene.question.empty() && panel_.panel() != nullptr;
  s.question_serial = static_cast<std::uint32_t>(panel_.serial());
  s.question_gain_db = static_cast<float>(question_gain_db_);
  if (s.question_active) {
    s.answer_buttons_world_m =
        std::array<glm::vec3, 2>{panel_.button_centre_world_m(render::QuestionPanel::kYesButton),
                                 panel_.button_centre_world_m(render::QuestionPanel::kNoButton)};
  }
  if (const games::FormPage* page = panel_.form()) {
    PatientForm form;
    form.serial = static_cast<std::uint32_t>(panel_.serial());
    form.selected = page->selected;
    for (std::size_t b = 0; b < page->buttons.size(); ++b)
      form.buttons_world_m.push_back(panel_.button_centre_world_m(static_cast<int>(b)));
    s.form = std::move(form);
  }
  session_.show_patient_scene(s);
}

void HeadsetInput::pose_at(double, Pose& pose) {
  session_.locate(devices_);
  if (!solver_ && devices_.head.valid) {
    if (Status seated = seat_patient(devices_.head); !seated)
      devices_.head.valid = false;  // cannot happen for the default humanoid
  }
  if (!solver_) {
    valid_ = false;
    pose = calibration_pose_;  // before the headset sees the head: the seated pose
    return;
  }
  const tracking::UpperBodyReport& report = solver_->solve(devices_, pose);
  valid_ = devices_.head.valid && report.wrist_tracked[static_cast<std::size_t>(hand_)];
}

bool HeadsetInput::tracking_valid(double) const {
  return valid_;
}

std::optional<int> HeadsetInput::pressed_button() const {
  if (panel_.panel() == nullptr)
    return std::nullopt;
  // Either hand may answer: a patient points with the arm that is less tired.
  for (int h = 0; h < tracking::kHandCount; ++h) {
    const tracking::DevicePose& aim = devices_.aim[static_cast<std::size_t>(h)];
    if (!session_.select_pressed(h) || !aim.valid)
      continue;
    const auto pointing =
        panel_.point(aim.position_m, aim.orientation * glm::vec3(0.0f, 0.0f, -1.0f));
    if (pointing.button >= 0)
      return pointing.button;
  }
  return std::nullopt;
}

std::optional<calibration::Answer> HeadsetInput::answer_question(double gain_db, double) {
  question_gain_db_ = gain_db;
  if (const auto button = pressed_button())
    return render::QuestionPanel::answer_of(*button);
  return std::nullopt;
}

std::optional<games::FormAction> HeadsetInput::form_action(double) {
  if (panel_.form() == nullptr)
    return std::nullopt;
  if (const auto button = pressed_button())
    return games::FormAction{games::FormAction::Kind::kPress, *button};
  return std::nullopt;
}

}  // namespace egoreach::xr
