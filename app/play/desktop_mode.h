#pragma once
// `egoreach-play --desktop`: the session in a window, for a therapist's preview or a patient
// without a headset. The mouse drives the playing hand (games/desktop/mouse_input.h), or a
// recorded motion plays (--motion FILE.bvh); the question is answered with Y / N or a click
// on the panel. Frames at 60 Hz; closing the window interrupts the session, its committed
// trials kept.

#include <memory>
#include <optional>
#include <string>

#include "desktop/desktop_clock.h"
#include "desktop/desktop_presenter.h"
#include "desktop/desktop_window.h"
#include "framework/input_source.h"
#include "render/question_panel.h"
#include "render/renderer.h"
#include "session/played_session.h"

namespace egoreach::play {

class DesktopMode final : public session::PlayMode {
 public:
  // A QGuiApplication must exist.
  explicit DesktopMode(std::optional<std::string> motion_bvh)
      : motion_bvh_(std::move(motion_bvh)) {}
  ~DesktopMode() override;

  Status prepare(const session::SessionPlan& plan) override;
  const BodyModel& body() const override { return *body_; }
  games::InputSource& input() override { return *input_; }
  games::FrameClock& clock() override { return *clock_; }
  games::FramePresenter* presenter() override { return presenter_.get(); }
  std::optional<std::string> interruption() const override;

 private:
  std::optional<std::string> motion_bvh_;
  std::unique_ptr<desktop::DesktopWindow> window_;
  std::unique_ptr<render::Renderer> renderer_;
  render::QuestionPanel panel_;
  std::unique_ptr<games::InputSource> input_;
  const BodyModel* body_ = nullptr;
  std::unique_ptr<desktop::DesktopClock> clock_;
  std::unique_ptr<desktop::DesktopPresenter> presenter_;
};

}  // namespace egoreach::play
