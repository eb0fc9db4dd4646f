// The desktop view under Xvfb, as the X server shows it (the window grabbed from the screen):
// a frame of a seated patient with an active air target, drawn by the desktop presenter, has
// the target's exact colour where the window's camera projects it and skin where the palm
// projects; the mouse sends the playing hand along the cursor's ray; a closed window ends
// the session (the presenter and the clock say so).
#include <QtTest>

#include <QGuiApplication>
#include <QImage>
#include <QScreen>

#include <glm/geometric.hpp>

#include "desktop/desktop_clock.h"
#include "desktop/desktop_presenter.h"
#include "desktop/desktop_window.h"
#include "desktop/mouse_input.h"
#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "render/palette.h"

using namespace egoreach;

namespace {

// Pixel (x, y up from the bottom, as the camera projects) of the grabbed image (rows from
// the top).
QColor at(const QImage& image, glm::vec2 pixel) {
  return image.pixelColor(static_cast<int>(pixel.x),
                          image.height() - 1 - static_cast<int>(pixel.y));
}

QString show(QColor c) {
  return QStringLiteral("(%1, %2, %3)").arg(c.red()).arg(c.green()).arg(c.blue());
}

}  // namespace

class TestDesktopView : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void cleanupTestCase();
  void frame_shows_the_target_and_the_hand();
  void mouse_moves_the_hand_along_the_cursor_ray();
  void closed_window_ends_the_session();

 private:
  std::unique_ptr<desktop::DesktopWindow> window_;
  std::unique_ptr<render::Renderer> renderer_;
};

void TestDesktopView::initTestCase() {
  auto window = desktop::DesktopWindow::open("test", 320, 240);
  QVERIFY2(window.ok(), window.ok() ? "" : window.error().c_str());
  window_ = std::move(window).value();
  auto renderer = render::Renderer::create();
  QVERIFY2(renderer.ok(), renderer.ok() ? "" : renderer.error().c_str());
  renderer_ = std::move(renderer).value();
}

void TestDesktopView::cleanupTestCase() {
  if (window_)
    window_->make_current();
  renderer_.reset();
  window_.reset();
}

void TestDesktopView::frame_shows_the_target_and_the_hand() {
  const Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  const Pose pose = simulation::make_seated_pose(skeleton);
  const BodyModel body = std::move(build_body_from_proportions(skeleton, pose)).value();
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, pose, global);
  BodyState state(body);
  state.update(body, global);
  games::Scene scene;
  games::SceneTarget target;
  target.name = "air";
  target.position_world_m =
      state.humanoid_pos_world_m[static_cast<int>(HumanoidJoint::kRightUpperArm)] +
      glm::vec3(0.0f, 0.0f, 0.4f);
  target.radius_m = 0.04f;
  target.state = games::TargetState::kShown;
  scene.targets.push_back(target);
  scene.active = 0;
  render::QuestionPanel panel;
  desktop::DesktopPresenter presenter(*window_, *renderer_, panel, skeleton, body,
                                      task::Handedness::kRight);
  games::PresentedFrame frame;
  frame.scene = &scene;
  frame.body = &body;
  frame.tracked = &state;
  frame.displayed = &state;
  frame.avatar_global = global;
  frame.tracked_global = global;
  // Twice: the second frame is drawn where the first left the window's camera.
  for (int i = 0; i < 2; ++i) {
    const Status shown = presenter.present(frame);
    QVERIFY2(shown.ok(), shown.ok() ? "" : shown.error().c_str());
  }
  QVERIFY(window_->camera().has_value());
  QTRY_VERIFY_WITH_TIMEOUT(window_->isExposed(), 5000);
  QTest::qWait(100);  // the X server has the last swap
  const QImage image = window_->screen()->grabWindow(window_->winId()).toImage();
  const render::Viewport viewport = window_->viewport();
  QCOMPARE(image.width(), viewport.width);
  QCOMPARE(image.height(), viewport.height);
  const auto t = render::project_to_pixel(*window_->camera(), viewport, target.position_world_m);
  QVERIFY(t.has_value());
  const QColor c = at(image, t->pixel);
  const glm::vec4 expected = render::palette::kTargetActive;
  QVERIFY2(std::abs(c.red() - std::lround(expected.r * 255)) <= 2 &&
               std::abs(c.green() - std::lround(expected.g * 255)) <= 2 &&
               std::abs(c.blue() - std::lround(expected.b * 255)) <= 2,
           qPrintable(show(c)));
  // The hanging right palm: skin (red over green over blue).
  const glm::vec3 palm = state.effector_goal_world_m(body, Effector::kRightHand);
  const auto p = render::project_to_pixel(*window_->camera(), viewport, palm);
  QVERIFY(p.has_value());
  const QColor s = at(image, p->pixel);
  QVERIFY2(s.red() > s.green() + 20 && s.green() > s.blue() + 10 && s.red() > 120,
           qPrintable(show(s)));
  // A corner: the room, not the target or the skin.
  QVERIFY(at(image, {1.0f, 1.0f}) != c);
}

void TestDesktopView::mouse_moves_the_hand_along_the_cursor_ray() {
  render::QuestionPanel panel;
  auto input = desktop::MouseInput::create(*window_, panel, 1.7f, task::Handedness::kRight);
  QVERIFY(input.ok());
  desktop::MouseInput& mouse = *input.value();
  QVERIFY(window_->camera().has_value());
  const render::Viewport viewport = window_->viewport();
  // The cursor over a point a forearm ahead of the right shoulder (reachable, in the air).
  const Pose seated = simulation::make_seated_pose(mouse.skeleton());
  std::vector<RigidTransform> global(static_cast<std::size_t>(mouse.skeleton().joint_count()));
  compute_global_transforms(mouse.skeleton(), seated, global);
  BodyState state(mouse.body());
  state.update(mouse.body(), global);
  const glm::vec3 aim =
      state.humanoid_pos_world_m[static_cast<int>(HumanoidJoint::kRightUpperArm)] +
      glm::vec3(0.0f, -0.1f, 0.45f);
  const auto projected = render::project_to_pixel(*window_->camera(), viewport, aim);
  QVERIFY(projected.has_value());
  const QPoint cursor(static_cast<int>(projected->pixel.x),
                      viewport.height - static_cast<int>(projected->pixel.y));
  QTest::mouseMove(window_.get(), cursor);
  QTRY_VERIFY_WITH_TIMEOUT(window_->cursor_pixel().has_value(), 2000);
  games::Scene scene;
  mouse.observe(scene, {}, 0.0);
  Pose pose = seated;
  mouse.pose_at(0.0, pose);
  QVERIFY(mouse.palm_goal_world_m().has_value());
  // The goal lies on the ray through the cursor's pixel, about where the cursor was put.
  const render::Ray ray =
      render::ray_through_pixel(*window_->camera(), viewport, *window_->cursor_pixel());
  const glm::vec3 to_goal = *mouse.palm_goal_world_m() - ray.origin_world_m;
  const float off_ray =
      glm::length(to_goal - glm::dot(to_goal, ray.direction_world) * ray.direction_world);
  QVERIFY2(off_ray < 0.002f, qPrintable(QString::number(off_ray)));
  QVERIFY2(glm::length(*mouse.palm_goal_world_m() - aim) < 0.02f,
           qPrintable(QString::number(glm::length(*mouse.palm_goal_world_m() - aim))));
  // And the hand went there: the palm of the posed body is at the goal (within reach).
  compute_global_transforms(mouse.skeleton(), pose, global);
  state.update(mouse.body(), global);
  const glm::vec3 palm = state.effector_goal_world_m(mouse.body(), Effector::kRightHand);
  QVERIFY2(glm::length(palm - *mouse.palm_goal_world_m()) < 0.01f,
           qPrintable(QString::number(glm::length(palm - *mouse.palm_goal_world_m()))));
}

void TestDesktopView::closed_window_ends_the_session() {
  desktop::DesktopClock clock(*window_);
  const Result<double> first = clock.next_frame_s();
  QVERIFY(first.ok());
  const Result<double> second = clock.next_frame_s();
  QVERIFY(second.ok() && second.value() > first.value());
  window_->close();
  QTRY_VERIFY_WITH_TIMEOUT((window_->process_events(), window_->closed()), 2000);
  const Result<double> after = clock.next_frame_s();
  QVERIFY(!after.ok());
  QVERIFY2(after.error().find("closed") != std::string::npos, after.error().c_str());
}

QTEST_MAIN(TestDesktopView)
#include "test_desktop_view.moc"
