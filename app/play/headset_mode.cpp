#include "headset_mode.h"

#include <chrono>
#include <cstdio>

#include "glx_binding_of_window.h"

namespace egoreach::play {
namespace {

constexpr std::chrono::microseconds kSpectatorBudget{3700};

}  // namespace

HeadsetMode::~HeadsetMode() {
  // GL objects go while their context is current.
  if (window_)
    window_->make_current();
  presenter_.reset();
  renderer_.reset();
  session_.reset();
}

Status HeadsetMode::prepare(const session::SessionPlan& plan) {
  xr::HeadsetOptions options;
  xr::GlxBinding binding;
  if (with_window_) {
    auto window = desktop::DesktopWindow::open("EgoReach: the patient's session", 640, 480);
    if (!window)
      return Error{"--xr: " + window.error()};
    window_ = std::move(window).value();
    auto glx = glx_binding_of(*window_);
    if (!glx)
      return Error{glx.error()};
    binding = glx.value();
    options.graphics = &binding;
    auto renderer = render::Renderer::create();
    if (!renderer)
      return Error{"--xr: " + renderer.error()};
    renderer_ = std::move(renderer).value();
    // The patient's frames come first: a view that would hold the headset's frame loop up
    // for more than a third of a 90 Hz frame (a software renderer) is not shown.
    const auto view = desktop::SpectatorWindow::time_one_view(*window_, *renderer_);
    if (view <= kSpectatorBudget) {
      spectator_ = std::make_unique<desktop::SpectatorWindow>(*window_, plan.profile.handedness);
    } else {
      std::fprintf(stderr,
                   "egoreach-play: the spectator view takes %.1f ms to draw on this machine, "
                   "which the headset's frames cannot spare: it stays off\n",
                   std::chrono::duration<double, std::milli>(view).count());
      window_->hide();
    }
  }
  auto session = xr::HeadsetSession::create(options);
  if (!session)
    return Error{session.error()};
  session_ = std::move(session).value();
  std::fprintf(stderr, "egoreach-play: %s\n", session_->description().c_str());
  auto input = xr::HeadsetInput::create(*session_, panel_, plan.height_m, plan.profile.handedness);
  if (!input)
    return Error{input.error()};
  input_ = std::move(input).value();
  clock_ = std::make_unique<xr::HeadsetClock>(*session_);
  presenter_ = std::make_unique<xr::HeadsetPresenter>(*session_, *input_, panel_, renderer_.get(),
                                                      spectator_.get());
  return {};
}

std::optional<std::string> HeadsetMode::interruption() const {
  return session_ ? session_->interruption() : std::nullopt;
}

void HeadsetMode::finish() {
  if (session_)
    session_->exit();
}

}  // namespace egoreach::play
