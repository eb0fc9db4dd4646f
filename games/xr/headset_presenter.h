#pragma once
// Shows each frame in the headset: the frame's draw list (the room and chair, the avatar in
// the displayed pose, the targets, the question panel and, while it is asked, both
// controllers' pointing rays with the button they point at lit), rendered for both eyes and
// submitted; a haptic pulse on the playing hand's controller when a target is reached; then
// the same frame in the spectator view, when there is one. Headless (no renderer), frames are
// ended without layers.

#include "framework/frame_presenter.h"
#include "render/avatar_geometry.h"
#include "render/draw_list.h"
#include "render/question_panel.h"
#include "render/renderer.h"
#include "render/room.h"
#include "render/spectator_view.h"
#include "xr/headset_input.h"
#include "xr/headset_session.h"
#include "xr/target_reached.h"

namespace egoreach::xr {

class HeadsetPresenter final : public games::FramePresenter {
 public:
  // Everything must outlive the presenter; renderer and spectator may be null.
  HeadsetPresenter(HeadsetSession& session, const HeadsetInput& input, render::QuestionPanel& panel,
                   render::Renderer* renderer, render::SpectatorView* spectator);

  Status present(const games::PresentedFrame& frame) override;

  // This frame's draw list (after present), for tests and benchmarks.
  const render::DrawList& draw_list() const { return list_; }

 private:
  HeadsetSession& session_;
  const HeadsetInput& input_;
  render::QuestionPanel& panel_;
  render::Renderer* renderer_;
  render::SpectatorView* spectator_;
  render::AvatarGeometry avatar_;
  std::optional<render::RoomLayout> room_;
  TargetReachedDetector reached_;
  render::DrawList list_;
  std::array<render::PointerRay, tracking::kHandCount> pointers_{};
};

}  // namespace egoreach::xr
