#include "headset_mode.h"

#include <chrono>
#include <cstdio>

#include "glx_binding_of_window.h"
#include "session/progress_lines.h"
#include "xr/headset_calibration_phase.h"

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
  if (Status calibrated = calibrate(plan); !calibrated) {
    session_->exit();
    return Error{calibrated.error() + "; nothing was written"};
  }
  clock_ = std::make_unique<xr::HeadsetClock>(*session_);
  presenter_ = std::make_unique<xr::HeadsetPresenter>(*session_, *input_, panel_, renderer_.get(),
                                                      spectator_.get());
  return {};
}

Status HeadsetMode::calibrate(const session::SessionPlan& plan) {
  xr::CalibrationPhaseOptions phase;
  phase.hand = plan.profile.handedness;
  phase.renderer = renderer_.get();
  phase.spectator = spectator_.get();
  phase.stop = stop_;
  auto outcome = xr::run_headset_calibration(*session_, phase);
  if (!outcome) {
    if (planned_session_)
      session::print_calibration_failed_line(stdout, *planned_session_, outcome.error());
    return Error{outcome.error()};
  }
  const tracking::HeadsetCalibration& c = outcome.value().calibration;
  const tracking::BodyProportions& p = c.proportions;
  std::fprintf(stderr,
               "egoreach-play: calibrated in %d attempt(s): stature %.3f m, eyes %.3f m above "
               "the floor, shoulders %.3f m apart, upper arm %.3f m, forearm %.3f m\n",
               outcome.value().attempts, double(p.stature_m), double(p.eye_height_m),
               double(p.shoulder_width_m), double(p.upper_arm_m), double(p.forearm_m));
  for (const int side : {tracking::kLeft, tracking::kRight}) {
    const tracking::GripOffset& g = c.grips[side];
    std::fprintf(stderr,
                 "egoreach-play: calibration, %s grip: wrist_in_grip_m %.5f %.5f %.5f distal "
                 "%.5f %.5f %.5f radial %.5f %.5f %.5f palmar %.5f %.5f %.5f\n",
                 side == tracking::kLeft ? "left" : "right", double(g.wrist_in_grip_m.x),
                 double(g.wrist_in_grip_m.y), double(g.wrist_in_grip_m.z), double(g.distal.x),
                 double(g.distal.y), double(g.distal.z), double(g.radial.x), double(g.radial.y),
                 double(g.radial.z), double(g.palmar.x), double(g.palmar.y), double(g.palmar.z));
  }
  if (planned_session_)
    session::print_calibration_line(stdout, *planned_session_, outcome.value().attempts, c);
  auto input = xr::HeadsetInput::create(*session_, panel_, c, plan.profile.handedness);
  if (!input)
    return Error{input.error()};
  input_ = std::move(input).value();
  measured_ = p;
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
