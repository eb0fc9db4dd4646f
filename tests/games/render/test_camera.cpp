// Cameras: an OpenXR field of view maps its four edge directions onto the viewport's edges,
// whatever its asymmetry; a pixel's ray and a point's projection are inverse to each other
// for any camera pose and any pixel; a point behind the eye does not project; look-at and
// pose cameras put what they look at in the viewport's centre.
#include <QtTest>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/camera.h"

using namespace egoreach::render;

namespace {

glm::quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<float> n;
  return glm::normalize(glm::quat(n(rng), n(rng), n(rng), n(rng)));
}

}  // namespace

class TestCamera : public QObject {
  Q_OBJECT
 private slots:
  void fov_edges_land_on_viewport_edges();
  void rays_and_projections_are_inverse();
  void behind_the_eye_does_not_project();
  void cameras_look_at_the_centre();
};

void TestCamera::fov_edges_land_on_viewport_edges() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(0.2f, 1.2f);
  for (int run = 0; run < 500; ++run) {
    const float left = -angle(rng), right = angle(rng), up = angle(rng), down = -angle(rng);
    const Camera c = camera_from_pose(glm::vec3(0.0f), glm::quat(1, 0, 0, 0),
                                      projection_from_fov(left, right, up, down));
    const Viewport v{0, 0, 1000, 800};
    const float d = 3.0f;
    // The eye looks down -Z: an edge at angle a is at x = tan(a) d.
    const auto at = [&](float x, float y) {
      return project_to_pixel(c, v, glm::vec3(x * d, y * d, -d)).value().pixel;
    };
    QVERIFY(std::abs(at(std::tan(left), 0.0f).x - 0.0f) < 1e-2f);
    QVERIFY(std::abs(at(std::tan(right), 0.0f).x - 1000.0f) < 1e-2f);
    QVERIFY(std::abs(at(0.0f, std::tan(up)).y - 800.0f) < 1e-2f);
    QVERIFY(std::abs(at(0.0f, std::tan(down)).y - 0.0f) < 1e-2f);
    QVERIFY(std::abs(project_to_pixel(c, v, {0.0f, 0.0f, -d})->depth_m - d) < 1e-5f);
  }
}

void TestCamera::rays_and_projections_are_inverse() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int run = 0; run < 2000; ++run) {
    const glm::vec3 position(4.0f * unit(rng) - 2.0f, 2.0f * unit(rng), 4.0f * unit(rng) - 2.0f);
    const Camera c = camera_from_pose(position, random_rotation(rng),
                                      projection_from_fov(-0.4f - unit(rng), 0.4f + unit(rng),
                                                          0.4f + unit(rng), -0.4f - unit(rng)));
    const Viewport v{static_cast<int>(unit(rng) * 50), static_cast<int>(unit(rng) * 50), 640, 480};
    const glm::vec2 pixel(static_cast<float>(v.x) + unit(rng) * 640.0f,
                          static_cast<float>(v.y) + unit(rng) * 480.0f);
    const Ray ray = ray_through_pixel(c, v, pixel);
    QVERIFY(std::abs(glm::length(ray.direction_world) - 1.0f) < 1e-5f);
    QCOMPARE(ray.origin_world_m, position);
    const float t = 0.1f + 10.0f * unit(rng);
    const auto back = project_to_pixel(c, v, ray.origin_world_m + t * ray.direction_world);
    QVERIFY(back.has_value());
    QVERIFY2(glm::length(back->pixel - pixel) < 0.05f,
             qPrintable(QString("pixel %1 %2 came back as %3 %4")
                            .arg(pixel.x)
                            .arg(pixel.y)
                            .arg(back->pixel.x)
                            .arg(back->pixel.y)));
  }
}

void TestCamera::behind_the_eye_does_not_project() {
  const Camera c = camera_from_pose({0.0f, 1.0f, 0.0f}, glm::quat(1, 0, 0, 0),
                                    projection_from_fov(-0.7f, 0.7f, 0.7f, -0.7f));
  const Viewport v{0, 0, 100, 100};
  QVERIFY(!project_to_pixel(c, v, {0.0f, 1.0f, 1.0f}).has_value());
  QVERIFY(!project_to_pixel(c, v, {0.0f, 1.0f, 0.0f}).has_value());
  QVERIFY(project_to_pixel(c, v, {0.0f, 1.0f, -0.01f}).has_value());
}

void TestCamera::cameras_look_at_the_centre() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const Viewport v{0, 0, 800, 600};
  for (int run = 0; run < 500; ++run) {
    const glm::vec3 eye(3 * unit(rng), 1.5f + unit(rng), 3 * unit(rng));
    glm::vec3 target(unit(rng), 1.0f + 0.5f * unit(rng), unit(rng));
    if (glm::length(target - eye) < 0.5f)
      continue;
    const Camera look = look_at_camera(eye, target, 1.0f, v.aspect());
    QVERIFY(glm::length(project_to_pixel(look, v, target)->pixel - glm::vec2(400, 300)) < 0.05f);
    const glm::quat q = random_rotation(rng);
    const Camera pose = camera_from_pose(eye, q, projection_from_fov(-0.8f, 0.8f, 0.6f, -0.6f));
    const glm::vec3 ahead = eye + q * glm::vec3(0.0f, 0.0f, -2.0f);
    QVERIFY(glm::length(project_to_pixel(pose, v, ahead)->pixel - glm::vec2(400, 300)) < 0.05f);
    // +Y of the eye is up in the image.
    const glm::vec3 above = ahead + q * glm::vec3(0.0f, 0.3f, 0.0f);
    QVERIFY(project_to_pixel(pose, v, above)->pixel.y > 300.0f);
  }
}

QTEST_APPLESS_MAIN(TestCamera)
#include "test_camera.moc"
