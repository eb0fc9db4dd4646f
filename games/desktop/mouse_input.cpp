#include "desktop/mouse_input.h"

#include <glm/geometric.hpp>

#include "desktop/body_ray.h"
#include "desktop/desktop_answers.h"
#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"

namespace egoreach::desktop {

MouseInput::MouseInput(DesktopWindow& window, const render::QuestionPanel& panel, Effector hand)
    : window_(window), panel_(panel), hand_(hand), solver_(glm::vec3(0.0f, -1.0f, -1.0f)) {}

Result<std::unique_ptr<MouseInput>> MouseInput::create(DesktopWindow& window,
                                                       const render::QuestionPanel& panel,
                                                       float height_m, task::Handedness hand) {
  if (!(height_m >= 0.5f && height_m <= 2.5f))
    return make_error("desktop: the patient's height " + std::to_string(height_m) +
                      " m is outside [0.5, 2.5] m");
  std::unique_ptr<MouseInput> in(new MouseInput(window, panel, task::reaching_hand(hand)));
  in->skeleton_ = simulation::make_default_humanoid(height_m);
  in->seated_ = simulation::make_seated_pose(in->skeleton_);
  auto body = build_body_from_proportions(in->skeleton_, in->seated_);
  if (!body)
    return Error{"desktop: " + body.error()};
  in->body_ = std::move(body).value();
  in->state_ = BodyState(in->body_, BodyState::Detail::kSurface);
  in->global_.resize(static_cast<std::size_t>(in->skeleton_.joint_count()));
  compute_global_transforms(in->skeleton_, in->seated_, in->global_);
  in->state_.update(in->body_, in->global_);
  const EffectorShape& shape = in->body_.effector(in->hand_);
  in->chain_ = {shape.limb_root, shape.limb_mid, shape.joint};
  in->hand_rotation_world_ = in->global_[static_cast<std::size_t>(shape.joint)].rotation;
  return in;
}

void MouseInput::observe(const games::Scene& scene, const task::HandSample&, double) {
  const games::SceneTarget* target = scene.active_target();
  target_world_m_ = target != nullptr ? std::optional(target->position_world_m) : std::nullopt;
}

std::optional<glm::vec3> MouseInput::goal_from_cursor() const {
  if (!window_.camera() || !frame_input_.cursor_pixel)
    return std::nullopt;
  const render::Camera& camera = *window_.camera();
  const render::Ray ray =
      render::ray_through_pixel(camera, window_.viewport(), *frame_input_.cursor_pixel);
  const EffectorShape& shape = body_.effector(hand_);
  if (const auto hit = ray_hit_body(body_, state_, shape.elements, ray))
    return hit->point_world_m + hit->normal_world * shape.radius_m;
  // The plane through the target (or a reach ahead of the shoulder) facing the camera.
  const glm::vec3 shoulder = state_.humanoid_pos_world_m[static_cast<int>(
      hand_ == Effector::kLeftHand ? HumanoidJoint::kLeftUpperArm : HumanoidJoint::kRightUpperArm)];
  const glm::vec3 through = target_world_m_.value_or(shoulder + glm::vec3(0.0f, -0.1f, 0.45f));
  const glm::vec3 view = glm::normalize(through - camera.position_world_m);
  const glm::vec3 plane_point = through + view * depth_offset_m_;
  const float facing = glm::dot(ray.direction_world, view);
  if (!(facing > 1e-3f))
    return std::nullopt;
  const float t = glm::dot(plane_point - ray.origin_world_m, view) / facing;
  return ray.origin_world_m + t * ray.direction_world;
}

void MouseInput::pose_at(double, Pose& pose) {
  frame_input_ = window_.take_input();
  depth_offset_m_ += kWheelStepM * frame_input_.wheel_steps;
  if (auto goal = goal_from_cursor())
    palm_goal_ = goal;
  pose = seated_;
  compute_global_transforms(skeleton_, pose, global_);
  if (palm_goal_) {
    const EffectorShape& shape = body_.effector(hand_);
    // The IK places the wrist; the palm centre sits goal_fraction along the hand's axis.
    const glm::vec3 wrist_goal =
        *palm_goal_ - hand_rotation_world_ * (shape.goal_fraction * shape.axis_joint_m);
    (void)meet_limb_goal(skeleton_, chain_, solver_, wrist_goal, hand_rotation_world_, pose,
                         global_);
    compute_global_transforms(skeleton_, pose, global_);
  }
  state_.update(body_, global_);
}

std::optional<calibration::Answer> MouseInput::answer_question(double, double) {
  return desktop_answer(frame_input_, window_, panel_);
}

std::optional<games::FormAction> MouseInput::form_action(double) {
  return desktop_form_action(frame_input_, window_, panel_);
}

}  // namespace egoreach::desktop
