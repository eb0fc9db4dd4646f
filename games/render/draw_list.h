#pragma once
// What one frame draws, as data: built once per frame without any GL call (so it can be
// tested), then drawn by the Renderer for each eye and for the desktop window. Solid shapes
// (unit meshes placed by a model matrix), flat-shaded triangles (the trunk and head mesh),
// and glyph quads (the panel's text). Building reuses the vectors' capacity: after the
// first frames nothing is allocated.
// Units: metres; frame: world (Y up). Colours: sRGB, 0..1.

#include <cstdint>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace egoreach::render {

// The unit meshes: a sphere of radius 1 at the origin, a cylinder of radius 1 from y = 0 to
// y = 1, a box from -1 to 1 on each axis.
enum class Shape : std::uint8_t { kSphere, kCylinder, kBox };

struct SolidItem {
  Shape shape = Shape::kSphere;
  glm::mat4 model_world{1.0f};
  glm::vec4 colour{1.0f};
  float emission = 0.0f;  // 0: lit; 1: the colour itself whatever the light (targets, panel)
};

struct MeshVertex {
  glm::vec3 position_world_m{0.0f};
  glm::vec3 normal_world{0.0f, 1.0f, 0.0f};
  glm::vec4 colour{1.0f};
};

// One character of text: a quad from `origin_world_m` (its lower left corner) spanning
// `right_world_m` and `up_world_m`, showing glyph `code` (printable ASCII) of the font.
struct GlyphQuad {
  glm::vec3 origin_world_m{0.0f};
  glm::vec3 right_world_m{0.0f};
  glm::vec3 up_world_m{0.0f};
  glm::vec4 colour{1.0f};
  char code = ' ';
};

struct DrawList {
  std::vector<SolidItem> solids;
  std::vector<MeshVertex> triangles;  // three per triangle, flat-shaded
  std::vector<GlyphQuad> glyphs;

  void clear() {
    solids.clear();
    triangles.clear();
    glyphs.clear();
  }

  void add_sphere(glm::vec3 centre_m, float radius_m, glm::vec4 colour, float emission = 0.0f);
  // A box centred at centre_m, turned by `rotation`, with half extents along its own axes.
  void add_box(glm::vec3 centre_m, glm::quat rotation, glm::vec3 half_extents_m, glm::vec4 colour,
               float emission = 0.0f);
  // A cylinder between two points; nothing for a segment shorter than a micrometre.
  void add_cylinder(glm::vec3 from_m, glm::vec3 to_m, float radius_m, glm::vec4 colour,
                    float emission = 0.0f);
  // A capsule: the cylinder and a sphere at each end.
  void add_capsule(glm::vec3 from_m, glm::vec3 to_m, float radius_m, glm::vec4 colour,
                   float emission = 0.0f);
  // One flat triangle, wound counter-clockwise seen from the side its normal points to.
  void add_triangle(glm::vec3 a_m, glm::vec3 b_m, glm::vec3 c_m, glm::vec4 colour);
};

}  // namespace egoreach::render
