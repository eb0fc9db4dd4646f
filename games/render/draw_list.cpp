#include "render/draw_list.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace egoreach::render {
namespace {

// The rotation taking +Y onto the unit vector `dir` (the minimal one; a half turn about X
// for -Y).
glm::quat rotation_from_y(glm::vec3 dir) {
  const glm::vec3 y(0.0f, 1.0f, 0.0f);
  const float c = glm::dot(y, dir);
  if (c < -0.999999f)
    return glm::angleAxis(glm::pi<float>(), glm::vec3(1.0f, 0.0f, 0.0f));
  const glm::vec3 axis = glm::cross(y, dir);
  return glm::normalize(glm::quat(1.0f + c, axis.x, axis.y, axis.z));
}

}  // namespace

void DrawList::add_sphere(glm::vec3 centre_m, float radius_m, glm::vec4 colour, float emission) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), centre_m);
  m = glm::scale(m, glm::vec3(radius_m));
  solids.push_back({Shape::kSphere, m, colour, emission});
}

void DrawList::add_box(glm::vec3 centre_m, glm::quat rotation, glm::vec3 half_extents_m,
                       glm::vec4 colour, float emission) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), centre_m) * glm::mat4_cast(rotation);
  m = glm::scale(m, half_extents_m);
  solids.push_back({Shape::kBox, m, colour, emission});
}

void DrawList::add_cylinder(glm::vec3 from_m, glm::vec3 to_m, float radius_m, glm::vec4 colour,
                            float emission) {
  const glm::vec3 d = to_m - from_m;
  const float length = glm::length(d);
  if (!(length > 1e-6f))
    return;
  glm::mat4 m =
      glm::translate(glm::mat4(1.0f), from_m) * glm::mat4_cast(rotation_from_y(d / length));
  m = glm::scale(m, glm::vec3(radius_m, length, radius_m));
  solids.push_back({Shape::kCylinder, m, colour, emission});
}

void DrawList::add_capsule(glm::vec3 from_m, glm::vec3 to_m, float radius_m, glm::vec4 colour,
                           float emission) {
  add_cylinder(from_m, to_m, radius_m, colour, emission);
  add_sphere(from_m, radius_m, colour, emission);
  add_sphere(to_m, radius_m, colour, emission);
}

void DrawList::add_triangle(glm::vec3 a_m, glm::vec3 b_m, glm::vec3 c_m, glm::vec4 colour) {
  glm::vec3 n = glm::cross(b_m - a_m, c_m - a_m);
  const float length = glm::length(n);
  n = length > 0.0f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
  triangles.push_back({a_m, n, colour});
  triangles.push_back({b_m, n, colour});
  triangles.push_back({c_m, n, colour});
}

}  // namespace egoreach::render
