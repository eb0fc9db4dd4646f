#pragma once
// Shows each frame in the desktop window (--desktop): the window's pending input is handled
// first; the question panel opens before the view's camera; the panel button under the
// cursor is lit; the frame's draw list (the room and chair, the avatar in the displayed
// pose, the targets, the panel) is drawn from the observer camera. Once the window is
// closed no frame can be shown and the session stops (its trials kept).

#include <optional>

#include "desktop/desktop_window.h"
#include "egoreach/core/task/thesis_targets.h"
#include "framework/frame_presenter.h"
#include "render/avatar_geometry.h"
#include "render/draw_list.h"
#include "render/question_panel.h"
#include "render/renderer.h"
#include "render/room.h"

namespace egoreach::desktop {

class DesktopPresenter final : public games::FramePresenter {
 public:
  // Everything must outlive the presenter.
  DesktopPresenter(DesktopWindow& window, render::Renderer& renderer, render::QuestionPanel& panel,
                   const Skeleton& skeleton, const BodyModel& body, task::Handedness hand);

  Status present(const games::PresentedFrame& frame) override;
  const render::DrawList& draw_list() const { return list_; }

 private:
  DesktopWindow& window_;
  render::Renderer& renderer_;
  render::QuestionPanel& panel_;
  task::Handedness hand_;
  render::AvatarGeometry avatar_;
  std::optional<render::RoomLayout> room_;
  render::DrawList list_;
};

}  // namespace egoreach::desktop
