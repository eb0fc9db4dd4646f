#pragma once
// The desktop's mouse as the patient's input, for a patient without a headset or a
// therapist's preview. The patient is the default humanoid at their height, seated; the
// playing hand follows the cursor: where the ray from the view's camera through the cursor
// meets the body (not the playing arm itself), the palm is laid on the skin there;
// elsewhere it goes to where the ray crosses the plane through the active target facing the
// camera (with no target, a plane a reach ahead of the shoulder), moved nearer or farther by
// the mouse wheel (5 cm a step). The arm follows by the analytic limb IK; the rest of the body
// stays seated. The detection question is answered with Y / N or a click on the panel.
// Units: metres, seconds; frame: world (the patient faces +Z at the origin).

#include <memory>
#include <optional>
#include <vector>

#include "desktop/desktop_window.h"
#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/ik/limb_ik.h"
#include "egoreach/core/ik/limb_pose.h"
#include "egoreach/core/task/thesis_targets.h"
#include "framework/input_source.h"
#include "render/question_panel.h"

namespace egoreach::desktop {

class MouseInput final : public games::InputSource {
 public:
  static constexpr float kWheelStepM = 0.05f;

  // `window` and `panel` must outlive the input. Errors: a height outside [0.5, 2.5] m.
  static Result<std::unique_ptr<MouseInput>> create(DesktopWindow& window,
                                                    const render::QuestionPanel& panel,
                                                    float height_m, task::Handedness hand);

  const Skeleton& skeleton() const override { return skeleton_; }
  const BodyModel& body() const { return body_; }
  void observe(const games::Scene& scene, const task::HandSample& displayed_hand,
               double time_s) override;
  void pose_at(double time_s, Pose& pose) override;
  std::optional<calibration::Answer> answer_question(double gain_db, double time_s) override;
  std::optional<games::FormAction> form_action(double time_s) override;

  // Where the palm was sent in the last pose_at (empty before the cursor was seen).
  const std::optional<glm::vec3>& palm_goal_world_m() const { return palm_goal_; }

 private:
  MouseInput(DesktopWindow& window, const render::QuestionPanel& panel, Effector hand);
  std::optional<glm::vec3> goal_from_cursor() const;

  DesktopWindow& window_;
  const render::QuestionPanel& panel_;
  Effector hand_;
  Skeleton skeleton_;
  Pose seated_;
  BodyModel body_;
  BodyState state_;  // the body in the last pose, for the cursor's ray
  std::vector<RigidTransform> global_;
  LimbChain chain_;
  LimbIkSolver solver_;
  glm::quat hand_rotation_world_{1.0f, 0.0f, 0.0f, 0.0f};  // as seated
  std::optional<glm::vec3> target_world_m_;
  DesktopInput frame_input_;
  float depth_offset_m_ = 0.0f;
  std::optional<glm::vec3> palm_goal_;
};

}  // namespace egoreach::desktop
