// The renderer in a real OpenGL 3.3 core context (Mesa under Xvfb), read back pixel by
// pixel: a glowing target is its exact colour at its projected centre and as large as its
// radius, the nearer shape hides the farther, the background is the clear colour; writing
// linear colour into an sRGB image stores the same bytes as sRGB into a plain one; a glyph
// draws its font pixels exactly; and in a whole frame (room, seated avatar, a target) seen
// by two eyes 64 mm apart, the target and the palm are where their projections say, skin on
// the palm, and the target's image moves between the eyes by the stereo disparity.
#include "gl_context.h"  // epoxy before Qt's GL headers

#include <QtTest>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "render/avatar_geometry.h"
#include "render/bitmap_font.h"
#include "render/frame_content.h"
#include "render/palette.h"
#include "render/renderer.h"

using namespace egoreach;
using namespace egoreach::render;

namespace {

constexpr int kW = 320, kH = 240;

struct Rgb {
  int r = 0, g = 0, b = 0;
};

Rgb at(const std::vector<std::uint8_t>& pixels, int width, glm::vec2 pixel) {
  const int x = static_cast<int>(pixel.x), y = static_cast<int>(pixel.y);
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        4;
  return {pixels[i], pixels[i + 1], pixels[i + 2]};
}

bool near(Rgb c, glm::vec4 expected, int tolerance = 1) {
  return std::abs(c.r - static_cast<int>(std::lround(expected.r * 255))) <= tolerance &&
         std::abs(c.g - static_cast<int>(std::lround(expected.g * 255))) <= tolerance &&
         std::abs(c.b - static_cast<int>(std::lround(expected.b * 255))) <= tolerance;
}

QString show(Rgb c) {
  return QString("(%1, %2, %3)").arg(c.r).arg(c.g).arg(c.b);
}

Camera straight_ahead() {
  return camera_from_pose({0, 0, 0}, glm::quat(1, 0, 0, 0),
                          projection_from_fov(-0.6f, 0.6f, 0.45f, -0.45f));
}

// The centroid of the pixels of exactly `colour`.
std::optional<glm::vec2> centroid_of(const std::vector<std::uint8_t>& pixels, int w, int h,
                                     glm::vec4 colour) {
  glm::dvec2 sum(0.0);
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (near(at(pixels, w, {x, y}), colour)) {
        sum += glm::dvec2(x + 0.5, y + 0.5);
        ++n;
      }
  if (n == 0)
    return std::nullopt;
  return glm::vec2(sum / static_cast<double>(n));
}

}  // namespace

class TestRenderer : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void draws_what_the_list_holds();
  void linear_colour_in_an_srgb_image_stores_the_same_bytes();
  void a_glyph_draws_its_font_pixels();
  void both_eyes_see_the_frame_where_it_is();
  void cleanupTestCase() { renderer_.reset(); }

 private:
  testing::GlContext gl_;
  std::unique_ptr<Renderer> renderer_;
};

void TestRenderer::initTestCase() {
  QVERIFY2(gl_.create(), "no OpenGL 3.3 core context (run under xvfb-run)");
  auto r = Renderer::create();
  QVERIFY2(r.ok(), r.ok() ? "" : r.error().c_str());
  renderer_ = std::move(r).value();
}

void TestRenderer::draws_what_the_list_holds() {
  testing::Framebuffer fb;
  QVERIFY(fb.create(GL_RGBA8, kW, kH));
  DrawList list;
  const glm::vec3 target(0.0f, 0.0f, -2.0f);
  list.add_sphere(target, 0.3f, palette::kTargetActive, 1.0f);
  list.add_box({0.0f, 0.0f, -4.0f}, glm::quat(1, 0, 0, 0), {3.0f, 0.4f, 0.01f}, palette::kShirt);
  // A nearer box over the sphere's lower half.
  list.add_box({0.0f, -0.25f, -1.5f}, glm::quat(1, 0, 0, 0), {0.5f, 0.2f, 0.01f}, palette::kChair,
               1.0f);
  renderer_->upload(list);
  const Camera camera = straight_ahead();
  const Viewport v{0, 0, kW, kH};
  renderer_->draw(fb.framebuffer, camera, v, ColourEncoding::kSrgbBytes);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.framebuffer);
  const std::vector<std::uint8_t> px = Renderer::read_pixels(v);

  const glm::vec2 centre = project_to_pixel(camera, v, target)->pixel;
  QVERIFY2(near(at(px, kW, centre), palette::kTargetActive), qPrintable(show(at(px, kW, centre))));
  // Its silhouette's radius: the sphere's edge seen from the eye, upwards in the image.
  const float edge_angle = std::asin(0.3f / 2.0f);
  const glm::vec3 edge = glm::vec3(0.0f, std::tan(edge_angle) * 2.0f, -2.0f);
  const float radius_px = project_to_pixel(camera, v, edge)->pixel.y - centre.y;
  QVERIFY(near(at(px, kW, centre + glm::vec2(0, radius_px - 2)), palette::kTargetActive));
  QVERIFY(!near(at(px, kW, centre + glm::vec2(0, radius_px + 2)), palette::kTargetActive, 20));
  // The wall behind, lit: blue shirt cloth.
  const glm::vec2 wall = project_to_pixel(camera, v, {1.5f, 0.2f, -4.0f})->pixel;
  const Rgb w = at(px, kW, wall);
  QVERIFY2(w.b > w.r && w.b > w.g && w.b > 60, qPrintable(show(w)));
  // The nearer box hides the sphere's lower half.
  const glm::vec2 hidden = project_to_pixel(camera, v, target + glm::vec3(0, -0.2f, 0))->pixel;
  QVERIFY2(near(at(px, kW, hidden), palette::kChair), qPrintable(show(at(px, kW, hidden))));
  // Nothing: the clear colour.
  QVERIFY(near(at(px, kW, {2, kH - 3}), palette::kClear));
}

void TestRenderer::linear_colour_in_an_srgb_image_stores_the_same_bytes() {
  DrawList list;
  list.add_sphere({0.0f, 0.0f, -2.0f}, 0.5f, palette::kSkin, 1.0f);
  list.add_sphere({0.6f, 0.0f, -2.0f}, 0.2f, palette::kPanel, 1.0f);
  renderer_->upload(list);
  const Camera camera = straight_ahead();
  const Viewport v{0, 0, kW, kH};
  testing::Framebuffer plain, srgb;
  QVERIFY(plain.create(GL_RGBA8, kW, kH));
  QVERIFY(srgb.create(GL_SRGB8_ALPHA8, kW, kH));
  renderer_->draw(plain.framebuffer, camera, v, ColourEncoding::kSrgbBytes);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, plain.framebuffer);
  const std::vector<std::uint8_t> a = Renderer::read_pixels(v);
  renderer_->draw(srgb.framebuffer, camera, v, ColourEncoding::kLinear);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, srgb.framebuffer);
  const std::vector<std::uint8_t> b = Renderer::read_pixels(v);
  int largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i % 4 != 3)
      largest = std::max(largest, std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i])));
  }
  QVERIFY2(largest <= 2, qPrintable(QString("bytes differ by up to %1").arg(largest)));
  // And the linear bytes of that sRGB image are the colour's linear values.
  const glm::vec2 centre = project_to_pixel(camera, v, {0.0f, 0.0f, -2.0f})->pixel;
  QVERIFY(near(at(b, kW, centre), palette::kSkin, 2));
}

void TestRenderer::a_glyph_draws_its_font_pixels() {
  testing::Framebuffer fb;
  QVERIFY(fb.create(GL_RGBA8, kW, kH));
  const Camera camera = straight_ahead();
  const Viewport v{0, 0, kW, kH};
  for (const char c : {'H', 'g', '?', '7'}) {
    DrawList list;
    GlyphQuad g;
    g.origin_world_m = {-0.3f, -0.4f, -1.0f};
    g.right_world_m = {0.6f, 0.0f, 0.0f};
    g.up_world_m = {0.0f, 0.8f, 0.0f};
    g.colour = palette::kPanelText;
    g.code = c;
    list.glyphs.push_back(g);
    renderer_->upload(list);
    renderer_->draw(fb.framebuffer, camera, v, ColourEncoding::kSrgbBytes);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.framebuffer);
    const std::vector<std::uint8_t> px = Renderer::read_pixels(v);
    // The quad shows a whole cell: kCellWidth x kCellHeight font pixels, the glyph in its
    // upper left.
    for (int gy = 0; gy < kCellHeight; ++gy) {
      for (int gx = 0; gx < kCellWidth; ++gx) {
        const float u = (static_cast<float>(gx) + 0.5f) / kCellWidth;
        const float w = 1.0f - (static_cast<float>(gy) + 0.5f) / kCellHeight;
        const glm::vec3 p = g.origin_world_m + u * g.right_world_m + w * g.up_world_m;
        const Rgb colour = at(px, kW, project_to_pixel(camera, v, p)->pixel);
        const bool lit = near(colour, palette::kPanelText);
        QVERIFY2(
            lit == glyph_pixel(c, gx, gy),
            qPrintable(QString("'%1' pixel %2,%3 is %4").arg(c).arg(gx).arg(gy).arg(show(colour))));
      }
    }
  }
}

void TestRenderer::both_eyes_see_the_frame_where_it_is() {
  const Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  const Pose pose = simulation::make_seated_pose(skeleton);
  const BodyModel body = std::move(build_body_from_proportions(skeleton, pose)).value();
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, pose, global);
  BodyState state(body);
  state.update(body, global);
  const AvatarGeometry avatar(skeleton, body);
  const RoomLayout room = room_around(body, state);
  games::Scene scene;
  games::SceneTarget target;
  target.name = "air";
  target.position_world_m =
      state.humanoid_pos_world_m[static_cast<int>(HumanoidJoint::kRightUpperArm)] +
      glm::vec3(0.05f, -0.05f, 0.45f);
  target.radius_m = 0.05f;
  target.state = games::TargetState::kShown;
  scene.targets.push_back(target);
  scene.active = 0;
  FrameContent content;
  content.body = &body;
  content.displayed = &state;
  content.avatar = global;
  content.scene = &scene;
  content.room = &room;
  DrawList list;
  build_draw_list(avatar, content, list);
  renderer_->upload(list);

  // Eyes in front of the patient and to its right, looking at the hanging hand and the
  // target, 64 mm apart.
  const glm::vec3 palm = state.effector_goal_world_m(body, Effector::kRightHand);
  const glm::vec3 centre = palm + glm::vec3(-0.6f, 0.3f, 0.9f);
  const glm::vec3 look = glm::normalize(0.5f * (palm + target.position_world_m) - centre);
  const glm::quat orientation = glm::quatLookAt(look, glm::vec3(0, 1, 0));
  const glm::mat4 projection = projection_from_fov(-0.7f, 0.6f, 0.55f, -0.6f);
  const Viewport v{0, 0, kW, kH};
  std::array<std::vector<std::uint8_t>, 2> eyes;
  std::array<Camera, 2> cameras;
  for (int e = 0; e < 2; ++e) {
    const glm::vec3 eye = centre + orientation * glm::vec3(e == 0 ? -0.032f : 0.032f, 0, 0);
    cameras[e] = camera_from_pose(eye, orientation, projection);
    testing::Framebuffer fb;
    QVERIFY(fb.create(GL_SRGB8_ALPHA8, kW, kH));
    renderer_->draw(fb.framebuffer, cameras[e], v, ColourEncoding::kLinear);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.framebuffer);
    eyes[e] = Renderer::read_pixels(v);
    const glm::vec2 t = project_to_pixel(cameras[e], v, target.position_world_m)->pixel;
    QVERIFY2(near(at(eyes[e], kW, t), palette::kTargetActive, 2),
             qPrintable(show(at(eyes[e], kW, t))));
    // The palm: skin, lit (red over green over blue, bright).
    const Rgb p = at(eyes[e], kW, project_to_pixel(cameras[e], v, palm)->pixel);
    QVERIFY2(p.r > p.g && p.g > p.b && p.r > 120, qPrintable(show(p)));
    // The upper arm's sleeve: blue.
    const glm::vec3 elbow =
        state.humanoid_pos_world_m[static_cast<int>(HumanoidJoint::kRightLowerArm)];
    const glm::vec3 shoulder =
        state.humanoid_pos_world_m[static_cast<int>(HumanoidJoint::kRightUpperArm)];
    const Rgb s =
        at(eyes[e], kW, project_to_pixel(cameras[e], v, 0.5f * (elbow + shoulder))->pixel);
    QVERIFY2(s.b > s.r, qPrintable(show(s)));
  }
  // The target's image in each eye is where it projects, and the eyes differ by the
  // disparity of 64 mm at its depth.
  std::array<glm::vec2, 2> found{};
  for (int e = 0; e < 2; ++e) {
    const auto c = centroid_of(eyes[e], kW, kH, palette::kTargetActive);
    QVERIFY(c.has_value());
    found[e] = *c;
    const glm::vec2 expected = project_to_pixel(cameras[e], v, target.position_world_m)->pixel;
    QVERIFY2(glm::length(found[e] - expected) < 1.5f,
             qPrintable(QString("eye %1: found %2,%3 expected %4,%5")
                            .arg(e)
                            .arg(found[e].x)
                            .arg(found[e].y)
                            .arg(expected.x)
                            .arg(expected.y)));
  }
  const float depth = project_to_pixel(cameras[0], v, target.position_world_m)->depth_m;
  const float focal_px = static_cast<float>(kW) / (std::tan(0.6f) + std::tan(0.7f));
  const float disparity = found[0].x - found[1].x;
  QVERIFY2(
      std::abs(disparity - focal_px * 0.064f / depth) < 1.5f,
      qPrintable(
          QString("disparity %1 px, expected %2").arg(disparity).arg(focal_px * 0.064f / depth)));
  QVERIFY(eyes[0] != eyes[1]);
}

QTEST_MAIN(TestRenderer)
#include "test_renderer.moc"
