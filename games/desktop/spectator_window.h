#pragma once
// The desktop window as the spectator of a headset session (--xr): after the eyes, the
// therapist's window shows the same frame from the observer camera (a third-person view, to
// see the whole arm, the targets and the panel the patient points at). Closing it only
// hides the view: the patient's session goes on. The headset's frames come first: the view is
// drawn at most 30 times a second (a therapist watching needs no more), and less often when
// drawing it is slow (a software renderer), so that it takes at most a fifth of the time.

#include <chrono>

#include "desktop/desktop_window.h"
#include "egoreach/core/task/thesis_targets.h"
#include "render/spectator_view.h"

namespace egoreach::desktop {

class SpectatorWindow final : public render::SpectatorView {
 public:
  // `window` must outlive this.
  SpectatorWindow(DesktopWindow& window, task::Handedness hand) : window_(window), hand_(hand) {
    window_.set_hide_on_close(true);
  }
  void show(render::Renderer& renderer, const render::RoomLayout& room) override;

  // How long drawing the room in the window takes (the second of two draws, so that shader
  // compilation is not counted), for deciding before a session whether the view can run
  // beside the headset: one draw blocks the headset's frame loop for that long. Leaves the
  // renderer's upload empty.
  static std::chrono::steady_clock::duration time_one_view(DesktopWindow& window,
                                                           render::Renderer& renderer);

 private:
  static constexpr std::chrono::milliseconds kMinInterval{33};
  static constexpr int kTimeShare = 5;  // the next view after five times the last one took

  DesktopWindow& window_;
  task::Handedness hand_;
  std::chrono::steady_clock::time_point next_{};
};

}  // namespace egoreach::desktop
