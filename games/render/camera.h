#pragma once
// Cameras: where an eye (a headset's eye, the desktop's view) looks from and how it
// projects, as the matrices the renderer uses, and the same projection done on the CPU (a
// world point to its pixel, a pixel to its ray) for the desktop's mouse and for tests.
// Conventions: OpenXR's and OpenGL's: an eye looks down its -Z with +Y up; clip depth
// -1..1; pixel (0, 0) is the lower left corner of the viewport, y up.
// Units: metres, radians; frame: world.

#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace egoreach::render {

struct Viewport {
  int x = 0;
  int y = 0;
  int width = 1;
  int height = 1;
  float aspect() const { return static_cast<float>(width) / static_cast<float>(height); }
};

struct Camera {
  glm::mat4 view{1.0f};        // world -> eye
  glm::mat4 projection{1.0f};  // eye -> clip
  glm::vec3 position_world_m{0.0f};
};

inline constexpr float kNearM = 0.05f;
inline constexpr float kFarM = 50.0f;

// OpenXR's field of view (XrFovf: the angles of the left, right, up and down edges from
// the view direction, left and down negative) as an off-centre perspective projection.
// Precondition: angle_left < angle_right, angle_down < angle_up, all within (-pi/2, pi/2).
glm::mat4 projection_from_fov(float angle_left_rad, float angle_right_rad, float angle_up_rad,
                              float angle_down_rad, float near_m = kNearM, float far_m = kFarM);

// A camera at `position_world_m` turned by `orientation` (of the eye's frame in the world).
Camera camera_from_pose(glm::vec3 position_world_m, glm::quat orientation,
                        const glm::mat4& projection);

// A camera at `eye_world_m` looking at `target_world_m` with the world's +Y up, with a
// symmetric vertical field of view for a viewport of that aspect (width / height).
Camera look_at_camera(glm::vec3 eye_world_m, glm::vec3 target_world_m, float vertical_fov_rad,
                      float aspect);

// The pixel a world point projects to (continuous coordinates, (0, 0) the viewport's lower
// left corner) and its depth along the view in metres; empty behind the eye.
struct ProjectedPoint {
  glm::vec2 pixel{0.0f};
  float depth_m = 0.0f;
};
std::optional<ProjectedPoint> project_to_pixel(const Camera& camera, const Viewport& viewport,
                                               glm::vec3 point_world_m);

// The ray from the camera through a pixel (continuous coordinates as above): its origin
// (the camera position) and unit direction, world.
struct Ray {
  glm::vec3 origin_world_m{0.0f};
  glm::vec3 direction_world{0.0f, 0.0f, -1.0f};
};
Ray ray_through_pixel(const Camera& camera, const Viewport& viewport, glm::vec2 pixel);

}  // namespace egoreach::render
