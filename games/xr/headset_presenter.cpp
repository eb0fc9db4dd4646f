#include "xr/headset_presenter.h"

#include "render/frame_content.h"

namespace egoreach::xr {

HeadsetPresenter::HeadsetPresenter(HeadsetSession& session, const HeadsetInput& input,
                                   render::QuestionPanel& panel, render::Renderer* renderer,
                                   render::SpectatorView* spectator)
    : session_(session),
      input_(input),
      panel_(panel),
      renderer_(renderer),
      spectator_(spectator),
      avatar_(input.skeleton(), input.body()) {}

Status HeadsetPresenter::present(const games::PresentedFrame& frame) {
  const tracking::TrackedDevices& devices = input_.devices();
  if (devices.head.valid) {
    panel_.follow(*frame.scene, devices.head.position_m,
                  devices.head.orientation * glm::vec3(0.0f, 0.0f, -1.0f));
  }
  if (reached_.update(*frame.scene))
    session_.pulse(input_.playing_hand());
  // The chair goes under the patient once the headset has seated them.
  if (!room_ && input_.tracking_valid(frame.time_s))
    room_ = render::room_around(*frame.body, *frame.tracked);

  render::FrameContent content;
  content.body = frame.body;
  content.displayed = frame.displayed;
  content.avatar = frame.avatar_global;
  content.scene = frame.scene;
  content.room = room_ ? &*room_ : nullptr;
  std::size_t pointer_count = 0;
  if (const render::Panel* panel = panel_.panel()) {
    content.panel = panel;
    for (int h = 0; h < tracking::kHandCount; ++h) {
      const tracking::DevicePose& aim = devices.aim[static_cast<std::size_t>(h)];
      if (!aim.valid)
        continue;
      const auto pointing =
          panel_.point(aim.position_m, aim.orientation * glm::vec3(0.0f, 0.0f, -1.0f));
      pointers_[pointer_count++] = pointing.ray;
      if (pointing.button >= 0)
        content.highlighted_button = pointing.button;
    }
  }
  content.pointers = std::span<const render::PointerRay>(pointers_.data(), pointer_count);

  if (renderer_ != nullptr) {
    render::build_draw_list(avatar_, content, list_);
    renderer_->upload(list_);
  }
  if (Status ended = session_.end_frame(renderer_); !ended)
    return ended;
  if (spectator_ != nullptr && renderer_ != nullptr)
    spectator_->show(*renderer_, room_.value_or(render::RoomLayout{}));
  return {};
}

}  // namespace egoreach::xr
