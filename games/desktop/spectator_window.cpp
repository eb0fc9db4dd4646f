#include "desktop/spectator_window.h"

#include <algorithm>

#include "desktop/desktop_view.h"
#include "render/draw_list.h"

namespace egoreach::desktop {

void SpectatorWindow::show(render::Renderer& renderer, const render::RoomLayout& room) {
  window_.process_events();
  (void)window_.take_input();  // the spectator takes no input
  if (window_.closed())
    return;
  const auto start = std::chrono::steady_clock::now();
  if (start < next_)
    return;
  draw_in_window(window_, renderer, window_camera(window_, room, hand_));
  const auto took = std::chrono::steady_clock::now() - start;
  next_ = start + std::max<std::chrono::steady_clock::duration>(kMinInterval, kTimeShare * took);
}

std::chrono::steady_clock::duration SpectatorWindow::time_one_view(DesktopWindow& window,
                                                                   render::Renderer& renderer) {
  const render::RoomLayout room;
  render::DrawList list;
  render::append_room(room, list);
  window.make_current();
  renderer.upload(list);
  const render::Camera camera = window_camera(window, room, task::Handedness::kRight);
  std::chrono::steady_clock::duration took{};
  for (int i = 0; i < 2; ++i) {
    const auto start = std::chrono::steady_clock::now();
    draw_in_window(window, renderer, camera);
    took = std::chrono::steady_clock::now() - start;
  }
  list.clear();
  renderer.upload(list);
  return took;
}

}  // namespace egoreach::desktop
