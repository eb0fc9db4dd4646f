#include "desktop_mode.h"

#include "desktop/mouse_input.h"
#include "desktop/replay_input.h"

namespace egoreach::play {

DesktopMode::~DesktopMode() {
  // GL objects go while their context is current.
  if (window_)
    window_->make_current();
  presenter_.reset();
  renderer_.reset();
}

Status DesktopMode::prepare(const session::SessionPlan& plan) {
  auto window = desktop::DesktopWindow::open("EgoReach", 1280, 800);
  if (!window)
    return Error{"--desktop: " + window.error()};
  window_ = std::move(window).value();
  auto renderer = render::Renderer::create();
  if (!renderer)
    return Error{"--desktop: " + renderer.error()};
  renderer_ = std::move(renderer).value();
  if (motion_bvh_) {
    auto replay = desktop::ReplayInput::create(*window_, panel_, *motion_bvh_, plan.profile);
    if (!replay)
      return Error{replay.error()};
    body_ = &replay.value()->body();
    input_ = std::move(replay).value();
  } else {
    auto mouse =
        desktop::MouseInput::create(*window_, panel_, plan.height_m, plan.profile.handedness);
    if (!mouse)
      return Error{mouse.error()};
    body_ = &mouse.value()->body();
    input_ = std::move(mouse).value();
  }
  clock_ = std::make_unique<desktop::DesktopClock>(*window_);
  presenter_ = std::make_unique<desktop::DesktopPresenter>(
      *window_, *renderer_, panel_, input_->skeleton(), *body_, plan.profile.handedness);
  return {};
}

std::optional<std::string> DesktopMode::interruption() const {
  if (window_ && window_->closed())
    return std::string("the desktop window was closed");
  return std::nullopt;
}

}  // namespace egoreach::play
