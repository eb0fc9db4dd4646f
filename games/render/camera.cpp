#include "render/camera.h"

#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace egoreach::render {

glm::mat4 projection_from_fov(float angle_left_rad, float angle_right_rad, float angle_up_rad,
                              float angle_down_rad, float near_m, float far_m) {
  assert(angle_left_rad < angle_right_rad && angle_down_rad < angle_up_rad);
  const float left = std::tan(angle_left_rad) * near_m;
  const float right = std::tan(angle_right_rad) * near_m;
  const float up = std::tan(angle_up_rad) * near_m;
  const float down = std::tan(angle_down_rad) * near_m;
  return glm::frustum(left, right, down, up, near_m, far_m);
}

Camera camera_from_pose(glm::vec3 position_world_m, glm::quat orientation,
                        const glm::mat4& projection) {
  Camera c;
  const glm::mat4 eye_to_world =
      glm::translate(glm::mat4(1.0f), position_world_m) * glm::mat4_cast(orientation);
  c.view = glm::inverse(eye_to_world);
  c.projection = projection;
  c.position_world_m = position_world_m;
  return c;
}

Camera look_at_camera(glm::vec3 eye_world_m, glm::vec3 target_world_m, float vertical_fov_rad,
                      float aspect) {
  Camera c;
  c.view = glm::lookAt(eye_world_m, target_world_m, glm::vec3(0.0f, 1.0f, 0.0f));
  c.projection = glm::perspective(vertical_fov_rad, aspect, kNearM, kFarM);
  c.position_world_m = eye_world_m;
  return c;
}

std::optional<ProjectedPoint> project_to_pixel(const Camera& camera, const Viewport& viewport,
                                               glm::vec3 point_world_m) {
  const glm::vec4 eye = camera.view * glm::vec4(point_world_m, 1.0f);
  if (!(eye.z < 0.0f))
    return std::nullopt;
  const glm::vec4 clip = camera.projection * eye;
  const glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
  ProjectedPoint p;
  p.pixel = glm::vec2(static_cast<float>(viewport.x), static_cast<float>(viewport.y)) +
            (ndc * 0.5f + 0.5f) *
                glm::vec2(static_cast<float>(viewport.width), static_cast<float>(viewport.height));
  p.depth_m = -eye.z;
  return p;
}

Ray ray_through_pixel(const Camera& camera, const Viewport& viewport, glm::vec2 pixel) {
  const glm::vec2 ndc =
      (pixel - glm::vec2(static_cast<float>(viewport.x), static_cast<float>(viewport.y))) /
          glm::vec2(static_cast<float>(viewport.width), static_cast<float>(viewport.height)) *
          2.0f -
      1.0f;
  const glm::mat4 clip_to_world = glm::inverse(camera.projection * camera.view);
  glm::vec4 far_point = clip_to_world * glm::vec4(ndc, 1.0f, 1.0f);
  far_point /= far_point.w;
  Ray ray;
  ray.origin_world_m = camera.position_world_m;
  ray.direction_world = glm::normalize(glm::vec3(far_point) - camera.position_world_m);
  return ray;
}

}  // namespace egoreach::render
