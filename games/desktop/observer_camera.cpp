#include "desktop/observer_camera.h"

#include <glm/geometric.hpp>

namespace egoreach::desktop {

render::Camera observer_camera(const render::RoomLayout& room, task::Handedness hand,
                               float aspect) {
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const glm::vec3 ahead = room.facing_world;
  // The patient's right is ahead x up.
  const glm::vec3 right = glm::cross(ahead, up);
  const glm::vec3 side = hand == task::Handedness::kRight ? right : -right;
  const glm::vec3 chest = room.seat_world_m + up * 0.38f + ahead * 0.12f;
  const glm::vec3 eye = room.seat_world_m + ahead * 1.45f + side * 0.45f + up * 0.72f;
  return render::look_at_camera(eye, chest, kObserverFovRad, aspect);
}

}  // namespace egoreach::desktop
