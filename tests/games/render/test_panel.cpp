// The question panel: placed before the eye, upright and facing it; its buttons sit in a
// row inside it, apart, below the text; every line of text and every glyph stays on the
// board; a ray meets the button it is aimed at (over a grid of aims covering the panel and
// beyond it, against the rectangles worked out here from the panel's size), misses beside
// the panel, from behind it, parallel to it or pointing away; the highlighted button is
// drawn lit.
#include <QtTest>

#include <cmath>

#include <glm/geometric.hpp>

#include "render/bitmap_font.h"
#include "render/palette.h"
#include "render/panel.h"
#include "render/question_panel.h"

using namespace egoreach::render;

namespace {

const char* kQuestion =
    "Did the movements you saw exactly correspond to the movements you performed?";

Panel make_panel(int answers, glm::vec3 eye = {0.3f, 1.2f, 0.1f},
                 glm::vec3 look = {0.2f, -0.3f, 1.0f}) {
  PanelContent content{"Question", kQuestion, {}, {}, -1};
  for (int i = 0; i < answers; ++i)
    content.answers.push_back(std::to_string(i + 1));
  return Panel(content, place_panel_before(eye, look));
}

glm::vec2 local_of(const Panel& p, glm::vec3 world) {
  const glm::vec3 l =
      glm::conjugate(p.placement().orientation) * (world - p.placement().centre_world_m);
  return {l.x, l.y};
}

}  // namespace

class TestPanel : public QObject {
  Q_OBJECT
 private slots:
  void placed_before_the_eye_facing_it();
  void layout_keeps_everything_on_the_board();
  void rays_meet_the_button_they_aim_at();
  void rays_that_cannot_meet_the_face_miss();
  void the_highlighted_button_is_lit();
  void the_question_panel_follows_the_scene();
};

void TestPanel::placed_before_the_eye_facing_it() {
  for (const glm::vec3 look : {glm::vec3(0, 0, 1), glm::vec3(1, -0.5f, 0),
                               glm::vec3(-0.3f, 0.9f, -1), glm::vec3(0, -1, 0)}) {
    const glm::vec3 eye(0.5f, 1.15f, -0.2f);
    const PanelPlacement p = place_panel_before(eye, look, 0.75f, 0.12f);
    glm::vec3 flat(look.x, 0.0f, look.z);
    flat = glm::length(flat) > 1e-3f ? glm::normalize(flat) : glm::vec3(0, 0, -1);
    QVERIFY(glm::length(p.centre_world_m - (eye + 0.75f * flat - glm::vec3(0, 0.12f, 0))) < 1e-5f);
    const glm::vec3 normal = p.orientation * glm::vec3(0, 0, 1);
    const glm::vec3 up = p.orientation * glm::vec3(0, 1, 0);
    QVERIFY(glm::length(normal + flat) < 1e-5f);            // faces back at the eye
    QVERIFY(glm::length(up - glm::vec3(0, 1, 0)) < 1e-5f);  // upright
  }
}

void TestPanel::layout_keeps_everything_on_the_board() {
  for (int answers = 1; answers <= 7; ++answers) {
    const Panel p = make_panel(answers);
    const float half_w = 0.5f * p.width_m(), half_h = 0.5f * p.height_m();
    QCOMPARE(static_cast<int>(p.buttons().size()), answers);
    for (std::size_t i = 0; i < p.buttons().size(); ++i) {
      const PanelRect& r = p.buttons()[i];
      QVERIFY(r.min_local_m.x >= -half_w + Panel::kMarginM - 1e-6f);
      QVERIFY(r.max_local_m.x <= half_w - Panel::kMarginM + 1e-6f);
      QVERIFY(r.min_local_m.y >= -half_h + Panel::kMarginM - 1e-6f);
      QVERIFY(r.max_local_m.x > r.min_local_m.x && r.max_local_m.y > r.min_local_m.y);
      if (i > 0)
        QVERIFY(r.min_local_m.x > p.buttons()[i - 1].max_local_m.x);  // left to right, apart
    }
    for (const std::string& line : p.text_lines()) {
      const float w =
          static_cast<float>(line.size()) * Panel::kTextCellM * kCellWidth / kCellHeight;
      QVERIFY(w <= p.width_m() - 2 * Panel::kMarginM + 1e-6f);
    }
    DrawList list;
    p.append(list, -1);
    std::size_t chars = std::string("Question").size();
    for (const std::string& line : p.text_lines())
      chars += line.size();
    for (const std::string& a : p.content().answers)
      chars += a.size();
    QCOMPARE(list.glyphs.size(), chars);
    const float top_of_buttons = p.buttons().front().max_local_m.y;
    int text_glyphs = 0;
    for (const GlyphQuad& g : list.glyphs) {
      for (const glm::vec3 corner :
           {g.origin_world_m, g.origin_world_m + g.right_world_m + g.up_world_m}) {
        const glm::vec2 l = local_of(p, corner);
        QVERIFY(std::abs(l.x) <= half_w + 1e-5f && std::abs(l.y) <= half_h + 1e-5f);
        // In front of the face.
        QVERIFY(glm::dot(corner - p.placement().centre_world_m, p.normal_world()) > 0.0f);
      }
      text_glyphs += local_of(p, g.origin_world_m).y > top_of_buttons ? 1 : 0;
    }
    QCOMPARE(
        static_cast<std::size_t>(text_glyphs), chars - [&] {
          std::size_t n = 0;
          for (const auto& a : p.content().answers)
            n += a.size();
          return n;
        }());
  }
}

void TestPanel::rays_meet_the_button_they_aim_at() {
  const glm::vec3 eye(0.3f, 1.2f, 0.1f);
  for (int answers : {2, 5}) {
    const Panel p = make_panel(answers, eye);
    const float half_w = 0.5f * p.width_m(), half_h = 0.5f * p.height_m();
    // The buttons' rectangles from the layout's rules: a row of equal buttons across the
    // inner width, 3 cm apart, kButtonHeightM high on the bottom margin.
    const float inner = p.width_m() - 2 * Panel::kMarginM;
    const float w = (inner - static_cast<float>(answers - 1) * 0.03f) / static_cast<float>(answers);
    for (float x = -half_w - 0.05f; x <= half_w + 0.05f; x += 0.0037f) {
      for (float y = -half_h - 0.05f; y <= half_h + 0.05f; y += 0.0041f) {
        const glm::vec3 aim = p.to_world({x, y});
        const auto hit = p.hit(eye, glm::normalize(aim - eye));
        const bool on_panel = std::abs(x) <= half_w && std::abs(y) <= half_h;
        QCOMPARE(hit.has_value(), on_panel);
        if (!hit)
          continue;
        QVERIFY(glm::length(hit->point_world_m - aim) < 1e-4f);
        QVERIFY(std::abs(hit->distance_m - glm::length(aim - eye)) < 1e-4f);
        int expected = -1;
        const float bottom = -half_h + Panel::kMarginM;
        for (int i = 0; i < answers; ++i) {
          const float left = -0.5f * inner + static_cast<float>(i) * (w + 0.03f);
          if (x >= left + 1e-4f && x <= left + w - 1e-4f && y >= bottom + 1e-4f &&
              y <= bottom + Panel::kButtonHeightM - 1e-4f)
            expected = i;
        }
        const bool near_edge = [&] {
          for (int i = 0; i < answers; ++i) {
            const float left = -0.5f * inner + static_cast<float>(i) * (w + 0.03f);
            if (std::abs(x - left) < 1e-4f || std::abs(x - left - w) < 1e-4f)
              return true;
          }
          return std::abs(y - bottom) < 1e-4f ||
                 std::abs(y - bottom - Panel::kButtonHeightM) < 1e-4f;
        }();
        if (!near_edge)
          QCOMPARE(hit->button, expected);
      }
    }
  }
}

void TestPanel::rays_that_cannot_meet_the_face_miss() {
  const glm::vec3 eye(0.0f, 1.2f, 0.0f);
  const Panel p = make_panel(2, eye, {0, 0, 1});
  const glm::vec3 c = p.placement().centre_world_m;
  const glm::vec3 n = p.normal_world();
  QVERIFY(p.hit(eye, glm::normalize(c - eye)).has_value());
  QVERIFY(!p.hit(eye, -glm::normalize(c - eye)).has_value());  // pointing away
  QVERIFY(!p.hit(c - n * 0.5f, n).has_value());                // from behind
  QVERIFY(!p.hit(eye, p.placement().orientation * glm::vec3(1, 0, 0)).has_value());  // parallel
  QVERIFY(!p.hit(c + n * 0.5f + glm::vec3(0, 2, 0), -n).has_value());                // beside it
}

void TestPanel::the_highlighted_button_is_lit() {
  const Panel p = make_panel(2);
  for (int highlighted : {-1, 0, 1}) {
    DrawList list;
    p.append(list, highlighted);
    // The board, then one box per button.
    QCOMPARE(list.solids.size(), std::size_t{3});
    for (int b = 0; b < 2; ++b) {
      const glm::vec4 colour = list.solids[static_cast<std::size_t>(1 + b)].colour;
      QCOMPARE(colour == palette::kButtonHover, b == highlighted);
      QCOMPARE(colour == palette::kButton, b != highlighted);
    }
  }
}

void TestPanel::the_question_panel_follows_the_scene() {
  QuestionPanel q;
  egoreach::games::Scene scene;
  q.follow(scene, {0, 1.2f, 0}, {0, 0, 1});
  QVERIFY(q.panel() == nullptr);
  scene.question = kQuestion;
  q.follow(scene, {0, 1.2f, 0}, {0, 0, 1});
  QVERIFY(q.panel() != nullptr);
  QCOMPARE(q.serial(), 1);
  const glm::vec3 placed = q.panel()->placement().centre_world_m;
  // It stays put while the patient looks around.
  q.follow(scene, {0.2f, 1.3f, 0}, {1, 0, 0});
  QCOMPARE(q.panel()->placement().centre_world_m, placed);
  QCOMPARE(q.serial(), 1);
  // Pointing at Yes and No.
  for (int button : {QuestionPanel::kYesButton, QuestionPanel::kNoButton}) {
    const glm::vec3 from(0.1f, 1.0f, 0.2f);
    const auto pointing = q.point(from, glm::normalize(q.button_centre_world_m(button) - from));
    QCOMPARE(pointing.button, button);
    QVERIFY(pointing.ray.on_target);
    QVERIFY(std::abs(pointing.ray.length_m - glm::length(q.button_centre_world_m(button) - from)) <
            1e-4f);
  }
  QCOMPARE(QuestionPanel::answer_of(QuestionPanel::kYesButton), egoreach::calibration::Answer::yes);
  QCOMPARE(QuestionPanel::answer_of(QuestionPanel::kNoButton), egoreach::calibration::Answer::no);
  const auto away = q.point({0, 1, 0}, {0, 0, -1});
  QCOMPARE(away.button, -1);
  QCOMPARE(away.ray.length_m, QuestionPanel::kPointerReachM);
  // Answered: the scene stops asking and the panel closes; the next question opens anew.
  scene.question.clear();
  q.follow(scene, {0, 1.2f, 0}, {0, 0, 1});
  QVERIFY(q.panel() == nullptr);
  scene.question = kQuestion;
  q.follow(scene, {0, 1.2f, 0}, {1, 0, 0});
  QCOMPARE(q.serial(), 2);
  QVERIFY(glm::length(q.panel()->placement().centre_world_m - placed) > 0.1f);
}

QTEST_APPLESS_MAIN(TestPanel)
#include "test_panel.moc"
