#include "desktop/desktop_view.h"

#include <QOpenGLContext>

#include "desktop/observer_camera.h"

namespace egoreach::desktop {

render::Camera window_camera(const DesktopWindow& window, const render::RoomLayout& room,
                             task::Handedness hand) {
  return observer_camera(room, hand, window.viewport().aspect());
}

void draw_in_window(DesktopWindow& window, render::Renderer& renderer,
                    const render::Camera& camera) {
  window.set_camera(camera);
  window.make_current();
  renderer.draw(window.context().defaultFramebufferObject(), camera, window.viewport(),
                render::ColourEncoding::kSrgbBytes);
  window.swap();
}

}  // namespace egoreach::desktop
