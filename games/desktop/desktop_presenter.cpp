#include "desktop/desktop_presenter.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "desktop/desktop_answers.h"
#include "desktop/desktop_view.h"
#include "render/frame_content.h"

namespace egoreach::desktop {

DesktopPresenter::DesktopPresenter(DesktopWindow& window, render::Renderer& renderer,
                                   render::QuestionPanel& panel, const Skeleton& skeleton,
                                   const BodyModel& body, task::Handedness hand)
    : window_(window), renderer_(renderer), panel_(panel), hand_(hand), avatar_(skeleton, body) {}

Status DesktopPresenter::present(const games::PresentedFrame& frame) {
  window_.process_events();
  if (window_.closed())
    return make_error("the desktop window was closed");
  if (!room_)
    room_ = render::room_around(*frame.body, *frame.tracked);
  const render::Camera camera = window_camera(window_, *room_, hand_);
  const glm::vec3 forward = -glm::vec3(glm::inverse(camera.view)[2]);
  panel_.follow(*frame.scene, camera.position_world_m, forward);

  render::FrameContent content;
  content.body = frame.body;
  content.displayed = frame.displayed;
  content.avatar = frame.avatar_global;
  content.scene = frame.scene;
  content.room = &*room_;
  content.panel = panel_.panel();
  if (content.panel != nullptr)
    content.highlighted_button = cursor_pointing(window_, panel_).button;
  render::build_draw_list(avatar_, content, list_);
  window_.make_current();
  renderer_.upload(list_);
  draw_in_window(window_, renderer_, camera);
  return {};
}

}  // namespace egoreach::desktop
