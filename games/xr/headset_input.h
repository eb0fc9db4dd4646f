#pragma once
// The patient in the headset as the session's input. Each frame, every device the headset
// tracks, located at the frame's predicted display time, becomes the patient's pose through
// core's upper-body solver (tracking/upper_body_solver.h) on the patient's skeleton: the one
// the in-headset calibration built (its proportions, seated where it was made, the grips
// mounted as measured: tracking/headset_calibration.h), or, uncalibrated, the default
// humanoid at the patient's height, seated where the headset first sees the head (the seated
// pose turned and moved so that its eyes meet the headset's). The playing hand is tracked
// when its wrist is: from its controller's grip, or from hand tracking without one. The detection
// question is answered by pointing a controller's aim ray at the panel's Yes or No and
// pressing select; a questionnaire's page the same way, on a point of its scale then on
// its confirm button (with either hand: any controller profile has an aim pose and select,
// and a patient whose affected arm tires answers with the other; no thumbstick needed). On the
// simulated runtime its scripted patient is told, every frame, the scene it sees
// (XR_EGOREACH_simulated_patient). Units: metres, seconds; frame: world (headset_session.h).

#include <memory>
#include <optional>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/task/thesis_targets.h"
#include "egoreach/core/tracking/headset_calibration.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/core/tracking/upper_body_solver.h"
#include "framework/input_source.h"
#include "render/question_panel.h"
#include "xr/headset_session.h"

namespace egoreach::xr {

class HeadsetInput final : public games::InputSource {
 public:
  // `session` and `panel` must outlive the input. Errors: a height outside [0.5, 2.5] m.
  static Result<std::unique_ptr<HeadsetInput>> create(HeadsetSession& session,
                                                      const render::QuestionPanel& panel,
                                                      float height_m, task::Handedness hand);
  // On the calibrated skeleton, body and mounts (which should include every tracker and the
  // hand joints, for whichever the runtime reports).
  static Result<std::unique_ptr<HeadsetInput>> create(
      HeadsetSession& session, const render::QuestionPanel& panel,
      const tracking::HeadsetCalibration& calibration, task::Handedness hand);

  const Skeleton& skeleton() const override { return skeleton_; }
  const BodyModel& body() const { return body_; }
  void observe(const games::Scene& scene, const task::HandSample& displayed_hand,
               double time_s) override;
  void pose_at(double time_s, Pose& pose) override;
  bool tracking_valid(double time_s) const override;
  std::optional<calibration::Answer> answer_question(double gain_db, double time_s) override;
  std::optional<games::FormAction> form_action(double time_s) override;

  // This frame's devices (after pose_at).
  const tracking::TrackedDevices& devices() const { return devices_; }
  int playing_hand() const { return hand_; }

 private:
  HeadsetInput(HeadsetSession& session, const render::QuestionPanel& panel, int hand);
  // The panel's button a controller pointed at when its select went down this frame.
  std::optional<int> pressed_button() const;
  // Places the seated pose under the headset's first head pose and starts the solver there.
  Status seat_patient(const tracking::DevicePose& head);

  HeadsetSession& session_;
  const render::QuestionPanel& panel_;
  int hand_;
  Skeleton skeleton_;
  Pose seated_;  // the default seated pose, at the origin facing +Z
  BodyModel body_;
  tracking::HeadsetModel mounts_;
  std::optional<tracking::UpperBodySolver> solver_;
  Pose calibration_pose_;  // the seated pose where the patient sits
  tracking::TrackedDevices devices_;
  bool valid_ = false;
  double question_gain_db_ = 0.0;
};

}  // namespace egoreach::xr
