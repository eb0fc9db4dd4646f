#include "render/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>

#include "render/bitmap_font.h"
#include "render/palette.h"

namespace egoreach::render {
namespace {

// Lit shapes: a key light from above and in front, a light from the eye so that nothing
// facing the viewer is black, and ambient light strong enough that a hand in its own shade
// still reads as skin. `emission` 1 shows the colour unlit.
constexpr const char* kSolidVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 vertex_colour;
uniform mat4 view_projection;
uniform mat4 model;
uniform mat3 normal_matrix;
out vec3 world_position;
out vec3 world_normal;
out vec4 colour_in;
void main() {
  vec4 world = model * vec4(position, 1.0);
  world_position = world.xyz;
  world_normal = normal_matrix * normal;
  colour_in = vertex_colour;
  gl_Position = view_projection * world;
}
)";

constexpr const char* kSolidFragment = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
in vec4 colour_in;
uniform vec4 colour;
uniform float emission;
uniform int use_vertex_colour;
uniform int linear_output;
uniform vec3 eye;
out vec4 fragment;
vec3 to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}
void main() {
  vec4 base = use_vertex_colour != 0 ? colour_in : colour;
  vec3 n = normalize(world_normal);
  vec3 to_eye = normalize(eye - world_position);
  if (dot(n, to_eye) < 0.0) n = -n;  // thin boards and open meshes are lit from both sides
  vec3 key = normalize(vec3(0.3, 1.0, 0.45));
  float light = 0.45 + 0.40 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, to_eye), 0.0);
  vec3 c = mix(base.rgb * min(light, 1.0), base.rgb, emission);
  fragment = vec4(linear_output != 0 ? to_linear(c) : c, base.a);
}
)";

constexpr const char* kTextVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 vertex_colour;
uniform mat4 view_projection;
out vec2 atlas_uv;
out vec4 colour_in;
void main() {
  atlas_uv = uv;
  colour_in = vertex_colour;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

constexpr const char* kTextFragment = R"(#version 330 core
in vec2 atlas_uv;
in vec4 colour_in;
uniform sampler2D atlas;
uniform int linear_output;
out vec4 fragment;
vec3 to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}
void main() {
  if (texture(atlas, atlas_uv).r < 0.5) discard;
  fragment = vec4(linear_output != 0 ? to_linear(colour_in.rgb) : colour_in.rgb, colour_in.a);
}
)";

Result<unsigned> compile(GLenum kind, const char* source, const char* name) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 2048> log{};
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    return make_error(std::string("renderer: the ") + name +
                      " shader does not compile: " + log.data());
  }
  return shader;
}

Result<unsigned> link(const char* vertex, const char* fragment, const char* name) {
  auto vs = compile(GL_VERTEX_SHADER, vertex, name);
  if (!vs)
    return Error{vs.error()};
  auto fs = compile(GL_FRAGMENT_SHADER, fragment, name);
  if (!fs) {
    glDeleteShader(vs.value());
    return Error{fs.error()};
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs.value());
  glAttachShader(program, fs.value());
  glLinkProgram(program);
  glDeleteShader(vs.value());
  glDeleteShader(fs.value());
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 2048> log{};
    glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(program);
    return make_error(std::string("renderer: the ") + name +
                      " program does not link: " + log.data());
  }
  return program;
}

// A glyph's quad as two triangles, in its own (right, up) coordinates.
constexpr std::array<glm::vec2, 6> kGlyphCorners = {
    {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}}};

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// Unit meshes as non-indexed triangles of (position, normal).
struct ShapeVertex {
  glm::vec3 position;
  glm::vec3 normal;
};

void push_quad(std::vector<ShapeVertex>& v, ShapeVertex a, ShapeVertex b, ShapeVertex c,
               ShapeVertex d) {
  v.insert(v.end(), {a, b, c, a, c, d});
}

void append_sphere(std::vector<ShapeVertex>& v) {
  constexpr int kSlices = 20, kStacks = 12;
  const auto at = [](int slice, int stack) {
    const float theta = glm::two_pi<float>() * static_cast<float>(slice) / kSlices;
    const float phi = glm::pi<float>() * static_cast<float>(stack) / kStacks;
    const glm::vec3 p(std::sin(phi) * std::cos(theta), std::cos(phi),
                      std::sin(phi) * std::sin(theta));
    return ShapeVertex{p, p};
  };
  for (int stack = 0; stack < kStacks; ++stack)
    for (int slice = 0; slice < kSlices; ++slice)
      push_quad(v, at(slice, stack), at(slice + 1, stack), at(slice + 1, stack + 1),
                at(slice, stack + 1));
}

void append_cylinder(std::vector<ShapeVertex>& v) {
  constexpr int kSlices = 20;
  for (int s = 0; s < kSlices; ++s) {
    const float a0 = glm::two_pi<float>() * static_cast<float>(s) / kSlices;
    const float a1 = glm::two_pi<float>() * static_cast<float>(s + 1) / kSlices;
    const glm::vec3 n0(std::cos(a0), 0.0f, std::sin(a0)), n1(std::cos(a1), 0.0f, std::sin(a1));
    push_quad(v, {n0, n0}, {n0 + glm::vec3(0, 1, 0), n0}, {n1 + glm::vec3(0, 1, 0), n1}, {n1, n1});
    const glm::vec3 up(0, 1, 0), down(0, -1, 0);
    v.insert(v.end(), {{up, up}, {n1 + up, up}, {n0 + up, up}});
    v.insert(v.end(), {{glm::vec3(0.0f), down}, {n0, down}, {n1, down}});
  }
}

void append_box(std::vector<ShapeVertex>& v) {
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {-1.0f, 1.0f}) {
      glm::vec3 n(0.0f), u(0.0f), w(0.0f);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1.0f;
      w[(axis + 2) % 3] = 1.0f;
      push_quad(v, {n - u - w, n}, {n + u - w, n}, {n + u + w, n}, {n - u + w, n});
    }
  }
}

void set_vertex_layout(int stride_floats, std::initializer_list<std::pair<int, int>> attributes) {
  int offset = 0;
  for (const auto& [location, size] : attributes) {
    glEnableVertexAttribArray(static_cast<GLuint>(location));
    glVertexAttribPointer(
        static_cast<GLuint>(location), size, GL_FLOAT, GL_FALSE,
        stride_floats * static_cast<GLsizei>(sizeof(float)),
        reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset) * sizeof(float)));
    offset += size;
  }
}

// Grows a dynamic buffer to hold `bytes` (doubling) and fills it.
void fill_buffer(unsigned buffer, std::size_t& capacity_bytes, const void* data,
                 std::size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  if (bytes > capacity_bytes) {
    capacity_bytes = std::max(bytes, 2 * capacity_bytes);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_bytes), nullptr,
                 GL_DYNAMIC_DRAW);
  }
  if (bytes > 0)
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create() {
  std::unique_ptr<Renderer> r(new Renderer());
  if (Status s = r->build(); !s)
    return Error{s.error()};
  return r;
}

Status Renderer::build() {
  const GLubyte* version = glGetString(GL_VERSION);
  if (version == nullptr)
    return make_error("renderer: no current OpenGL context");
  if (epoxy_gl_version() < 33 || epoxy_is_desktop_gl() == 0) {
    return make_error(std::string("renderer: OpenGL 3.3 or later is needed; the context offers ") +
                      reinterpret_cast<const char*>(version));
  }
  auto solid = link(kSolidVertex, kSolidFragment, "solid");
  if (!solid)
    return Error{solid.error()};
  solid_program_ = solid.value();
  auto text = link(kTextVertex, kTextFragment, "text");
  if (!text)
    return Error{text.error()};
  text_program_ = text.value();
  const auto at = [](unsigned program, const char* name) {
    return glGetUniformLocation(program, name);
  };
  u_view_projection_ = at(solid_program_, "view_projection");
  u_model_ = at(solid_program_, "model");
  u_normal_matrix_ = at(solid_program_, "normal_matrix");
  u_colour_ = at(solid_program_, "colour");
  u_emission_ = at(solid_program_, "emission");
  u_vertex_colour_ = at(solid_program_, "use_vertex_colour");
  u_eye_ = at(solid_program_, "eye");
  u_linear_ = at(solid_program_, "linear_output");
  u_text_view_projection_ = at(text_program_, "view_projection");
  u_text_linear_ = at(text_program_, "linear_output");
  u_atlas_ = at(text_program_, "atlas");

  std::vector<ShapeVertex> shapes;
  sphere_.first = 0;
  append_sphere(shapes);
  sphere_.count = static_cast<int>(shapes.size());
  cylinder_.first = static_cast<int>(shapes.size());
  append_cylinder(shapes);
  cylinder_.count = static_cast<int>(shapes.size()) - cylinder_.first;
  box_.first = static_cast<int>(shapes.size());
  append_box(shapes);
  box_.count = static_cast<int>(shapes.size()) - box_.first;
  glGenVertexArrays(1, &shape_vao_);
  glBindVertexArray(shape_vao_);
  glGenBuffers(1, &shape_vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, shape_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(shapes.size() * sizeof(ShapeVertex)),
               shapes.data(), GL_STATIC_DRAW);
  set_vertex_layout(6, {{0, 3}, {1, 3}});

  glGenVertexArrays(1, &mesh_vao_);
  glBindVertexArray(mesh_vao_);
  glGenBuffers(1, &mesh_vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
  static_assert(sizeof(MeshVertex) == 10 * sizeof(float));
  set_vertex_layout(10, {{0, 3}, {1, 3}, {2, 4}});

  glGenVertexArrays(1, &glyph_vao_);
  glBindVertexArray(glyph_vao_);
  glGenBuffers(1, &glyph_vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, glyph_vbo_);
  set_vertex_layout(9, {{0, 3}, {1, 2}, {2, 4}});
  glBindVertexArray(0);

  const std::vector<std::uint8_t> atlas = font_atlas();
  glGenTextures(1, &font_texture_);
  glBindTexture(GL_TEXTURE_2D, font_texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kAtlasWidth, kAtlasHeight, 0, GL_RED, GL_UNSIGNED_BYTE,
               atlas.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return make_error("renderer: OpenGL error " + std::to_string(error) + " while setting up");
  return {};
}

Renderer::~Renderer() {
  glDeleteTextures(1, &font_texture_);
  const std::array<GLuint, 3> buffers = {shape_vbo_, mesh_vbo_, glyph_vbo_};
  glDeleteBuffers(3, buffers.data());
  const std::array<GLuint, 3> arrays = {shape_vao_, mesh_vao_, glyph_vao_};
  glDeleteVertexArrays(3, arrays.data());
  glDeleteProgram(solid_program_);
  glDeleteProgram(text_program_);
}

void Renderer::upload(const DrawList& list) {
  list_ = &list;
  std::size_t mesh_bytes = mesh_capacity_ * sizeof(MeshVertex);
  fill_buffer(mesh_vbo_, mesh_bytes, list.triangles.data(),
              list.triangles.size() * sizeof(MeshVertex));
  mesh_capacity_ = mesh_bytes / sizeof(MeshVertex);
  mesh_vertices_ = static_cast<int>(list.triangles.size());

  // Each glyph: two triangles of (position, atlas uv, colour); the atlas' top row is row 0,
  // uploaded first, so v grows downwards in the image.
  glyph_scratch_.clear();
  const float du = static_cast<float>(kCellWidth) / kAtlasWidth;
  const float dv = static_cast<float>(kCellHeight) / kAtlasHeight;
  for (const GlyphQuad& g : list.glyphs) {
    const int cell = printable(g.code) - ' ';
    const float u0 = static_cast<float>(cell % kAtlasColumns) * du;
    const float v0 = static_cast<float>(cell / kAtlasColumns) * dv;
    const auto corner = [&](float x, float y) {
      const glm::vec3 p = g.origin_world_m + x * g.right_world_m + y * g.up_world_m;
      glyph_scratch_.insert(glyph_scratch_.end(), {p.x, p.y, p.z, u0 + x * du, v0 + (1.0f - y) * dv,
                                                   g.colour.r, g.colour.g, g.colour.b, g.colour.a});
    };
    for (const glm::vec2 c : kGlyphCorners)
      corner(c.x, c.y);
  }
  std::size_t glyph_bytes = glyph_capacity_ * 9 * sizeof(float);
  fill_buffer(glyph_vbo_, glyph_bytes, glyph_scratch_.data(),
              glyph_scratch_.size() * sizeof(float));
  glyph_capacity_ = glyph_bytes / (9 * sizeof(float));
  glyph_vertices_ = static_cast<int>(glyph_scratch_.size() / 9);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void Renderer::draw(unsigned framebuffer, const Camera& camera, const Viewport& viewport,
                    ColourEncoding encoding) {
  const int linear = encoding == ColourEncoding::kLinear ? 1 : 0;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
  if (linear)
    glEnable(GL_FRAMEBUFFER_SRGB);
  else
    glDisable(GL_FRAMEBUFFER_SRGB);
  glm::vec3 clear = palette::kClear;
  if (linear) {  // the sRGB image encodes what is written; a float image is linear
    for (int i = 0; i < 3; ++i)
      clear[i] = srgb_to_linear(clear[i]);
  }
  glClearColor(clear.r, clear.g, clear.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  if (list_ == nullptr)
    return;

  const glm::mat4 view_projection = camera.projection * camera.view;
  glUseProgram(solid_program_);
  glUniformMatrix4fv(u_view_projection_, 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(u_eye_, 1, glm::value_ptr(camera.position_world_m));
  glUniform1i(u_linear_, linear);
  glUniform1i(u_vertex_colour_, 0);
  glBindVertexArray(shape_vao_);
  for (const SolidItem& item : list_->solids) {
    const Range& range = item.shape == Shape::kSphere     ? sphere_
                         : item.shape == Shape::kCylinder ? cylinder_
                                                          : box_;
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(item.model_world)));
    glUniformMatrix4fv(u_model_, 1, GL_FALSE, glm::value_ptr(item.model_world));
    glUniformMatrix3fv(u_normal_matrix_, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    glUniform4fv(u_colour_, 1, glm::value_ptr(item.colour));
    glUniform1f(u_emission_, item.emission);
    glDrawArrays(GL_TRIANGLES, range.first, range.count);
  }
  if (mesh_vertices_ > 0) {
    const glm::mat4 identity(1.0f);
    const glm::mat3 identity3(1.0f);
    glUniformMatrix4fv(u_model_, 1, GL_FALSE, glm::value_ptr(identity));
    glUniformMatrix3fv(u_normal_matrix_, 1, GL_FALSE, glm::value_ptr(identity3));
    glUniform1i(u_vertex_colour_, 1);
    glUniform1f(u_emission_, 0.0f);
    glBindVertexArray(mesh_vao_);
    glDrawArrays(GL_TRIANGLES, 0, mesh_vertices_);
  }
  if (glyph_vertices_ > 0) {
    glUseProgram(text_program_);
    glUniformMatrix4fv(u_text_view_projection_, 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniform1i(u_text_linear_, linear);
    glUniform1i(u_atlas_, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, font_texture_);
    glBindVertexArray(glyph_vao_);
    glDrawArrays(GL_TRIANGLES, 0, glyph_vertices_);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_FRAMEBUFFER_SRGB);
}

std::vector<std::uint8_t> Renderer::read_pixels(const Viewport& viewport) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(viewport.width) *
                                   static_cast<std::size_t>(viewport.height) * 4);
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(viewport.x, viewport.y, viewport.width, viewport.height, GL_RGBA, GL_UNSIGNED_BYTE,
               pixels.data());
  return pixels;
}

}  // namespace egoreach::render
