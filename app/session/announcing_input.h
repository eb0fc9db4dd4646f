#pragma once
// The mode's input, passing on each new target the game activates (the scene's activation
// serial changes) to a callback: the progress line "target" of a planned session. The
// input sees the scene every frame before the game updates it, so a target is announced
// on the frame after it became active. Must not block: it runs in the game loop.

#include <functional>

#include "framework/input_source.h"

namespace egoreach::session {

class AnnouncingInput final : public games::InputSource {
 public:
  // `input` must outlive this one.
  AnnouncingInput(games::InputSource& input,
                  std::function<void(const games::SceneTarget&)> on_target)
      : input_(input), on_target_(std::move(on_target)) {}

  const Skeleton& skeleton() const override { return input_.skeleton(); }
  void observe(const games::Scene& scene, const task::HandSample& displayed_hand,
               double time_s) override {
    if (scene.activation_serial != serial_) {
      serial_ = scene.activation_serial;
      if (const games::SceneTarget* target = scene.active_target())
        on_target_(*target);
    }
    input_.observe(scene, displayed_hand, time_s);
  }
  void pose_at(double time_s, Pose& pose) override { input_.pose_at(time_s, pose); }
  bool tracking_valid(double time_s) const override { return input_.tracking_valid(time_s); }
  std::optional<calibration::Answer> answer_question(double gain_db, double time_s) override {
    return input_.answer_question(gain_db, time_s);
  }

 private:
  games::InputSource& input_;
  std::function<void(const games::SceneTarget&)> on_target_;
  int serial_ = 0;
};

}  // namespace egoreach::session
