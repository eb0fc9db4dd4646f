#pragma once
// `egoreach-play --xr`: the session in a headset, through the system's OpenXR runtime. With a
// display, the eyes are rendered in the OpenGL context of the therapist's spectator window
// (games/desktop: the same frame from a third-person view); without one, the session runs
// headless (XR_MND_headless, when the runtime offers it): tracked and timed, nothing shown.
// Before the session exists in the database, the in-headset calibration runs in its own frame
// loop (games/xr/headset_calibration_phase.h): it measures the patient now, so its skeleton,
// body and grip mounts replace the patient record's height and body dimensions for this
// session (the record is not changed). Its outcome goes to standard error ("egoreach-play:
// calibrated ..." and one "calibration, <hand> grip:" line per hand) and, for a planned
// session, as a progress line (session/progress_lines.h). A calibration that fails (every
// attempt), is stopped or loses the runtime ends the headset's session and fails prepare():
// nothing is written, a planned session stays planned.
// The patient's input comes from the located devices (games/xr/headset_input.h); the
// session ends the OpenXR way once the game is over. A runtime that ends or loses the session
// before then interrupts it: its committed trials are kept.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "desktop/desktop_window.h"
#include "desktop/spectator_window.h"
#include "render/question_panel.h"
#include "render/renderer.h"
#include "session/played_session.h"
#include "xr/headset_clock.h"
#include "xr/headset_input.h"
#include "xr/headset_presenter.h"
#include "xr/headset_session.h"

namespace egoreach::play {

class HeadsetMode final : public session::PlayMode {
 public:
  // `with_window`: a QGuiApplication on an X11 display exists, so the spectator window opens
  // and the eyes are rendered; otherwise the session is headless.
  // `stop`: a stop request, read during the calibration (may be null); `planned_session`:
  // the planned session's id, for the calibration's progress line (none: no line).
  HeadsetMode(bool with_window, const std::atomic<bool>* stop,
              std::optional<std::int64_t> planned_session)
      : with_window_(with_window), stop_(stop), planned_session_(planned_session) {}
  ~HeadsetMode() override;

  Status prepare(const session::SessionPlan& plan) override;
  const BodyModel& body() const override { return input_->body(); }
  games::InputSource& input() override { return *input_; }
  games::FrameClock& clock() override { return *clock_; }
  games::FramePresenter* presenter() override { return presenter_.get(); }
  std::optional<tracking::BodyProportions> measured_body() const override { return measured_; }
  std::optional<std::string> interruption() const override;
  void finish() override;

 private:
  Status calibrate(const session::SessionPlan& plan);

  bool with_window_;
  const std::atomic<bool>* stop_;
  std::optional<std::int64_t> planned_session_;
  std::unique_ptr<desktop::DesktopWindow> window_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<desktop::SpectatorWindow> spectator_;
  std::unique_ptr<xr::HeadsetSession> session_;
  render::QuestionPanel panel_;
  std::unique_ptr<xr::HeadsetInput> input_;
  std::unique_ptr<xr::HeadsetClock> clock_;
  std::unique_ptr<xr::HeadsetPresenter> presenter_;
  std::optional<tracking::BodyProportions> measured_;
};

}  // namespace egoreach::play
