// Questionnaire pages on the panel: every item of every built-in instrument, in every
// language the catalogue has and the dashboard's four, laid out with its scale's anchors
// and buttons, stays inside the panel: every glyph on the board and inside the margins, the
// text above the buttons, each button's label inside its button, the buttons apart and on
// the board, and the panel no taller than a view shows at once. Instruments a patient
// cannot answer on the panel (clinical scales, an age to type) have their item texts laid
// out the same way without buttons. A form's pages replace each other on a panel that stays
// where it opened, and the chosen point is drawn in its own colour.
#include <QtTest>

#include <algorithm>
#include <set>

#include <glm/geometric.hpp>

#include "egoreach/core/instruments/catalogue.h"
#include "framework/questionnaire_form.h"
#include "render/bitmap_font.h"
#include "render/palette.h"
#include "render/panel.h"
#include "render/question_panel.h"

using namespace egoreach;
using namespace egoreach::render;

namespace {

// At 0.75 m, 0.55 m is about 40 degrees: the whole panel in a headset's view at once.
constexpr float kMaxPanelHeightM = 0.55f;
constexpr float kToleranceM = 1e-4f;

glm::vec2 local_of(const Panel& p, glm::vec3 world) {
  const glm::vec3 l =
      glm::conjugate(p.placement().orientation) * (world - p.placement().centre_world_m);
  return {l.x, l.y};
}

// The four corners of a glyph quad, in the panel's plane.
std::array<glm::vec2, 4> corners(const Panel& p, const GlyphQuad& q) {
  return {local_of(p, q.origin_world_m), local_of(p, q.origin_world_m + q.right_world_m),
          local_of(p, q.origin_world_m + q.up_world_m),
          local_of(p, q.origin_world_m + q.right_world_m + q.up_world_m)};
}

bool inside(const PanelRect& r, glm::vec2 point) {
  return point.x >= r.min_local_m.x - kToleranceM && point.x <= r.max_local_m.x + kToleranceM &&
         point.y >= r.min_local_m.y - kToleranceM && point.y <= r.max_local_m.y + kToleranceM;
}

instruments::Catalogue catalogue() {
  auto loaded = instruments::load_default_catalogue();
  if (!loaded)
    qFatal("%s", loaded.error().c_str());
  return std::move(loaded).value();
}

std::set<std::string> languages(const instruments::Catalogue& c) {
  std::set<std::string> all{"en", "fr", "de", "it"};
  for (const instruments::Instrument& i : c.all())
    for (const auto& [language, texts] : i.texts)
      all.insert(language);
  return all;
}

// Every glyph of the panel's text on the board inside the margins and above the buttons;
// every label inside its button; the buttons apart, inside the margins.
void check_layout(const Panel& p, const std::string& what) {
  const float half_w = 0.5f * p.width_m();
  const float half_h = 0.5f * p.height_m();
  QVERIFY2(p.height_m() <= kMaxPanelHeightM, (what + ": panel too tall").c_str());
  const PanelRect inner{{-half_w + Panel::kMarginM, -half_h + Panel::kMarginM},
                        {half_w - Panel::kMarginM, half_h - Panel::kMarginM}};
  const float buttons_top = p.buttons().empty() ? -half_h : p.buttons().front().max_local_m.y;
  DrawList list;
  p.append(list, -1);
  std::size_t text_glyphs = 0;
  for (const std::string& line : p.text_lines())
    text_glyphs += line.size();
  text_glyphs += p.content().title.size();
  std::size_t label_glyphs = 0;
  for (const std::string& label : p.content().answers)
    label_glyphs += label.size();
  QCOMPARE(list.glyphs.size(), text_glyphs + label_glyphs);
  for (std::size_t g = 0; g < list.glyphs.size(); ++g) {
    for (const glm::vec2 c : corners(p, list.glyphs[g])) {
      QVERIFY2(inside(inner, c), (what + ": a glyph outside the margins").c_str());
      if (g < text_glyphs)
        QVERIFY2(c.y >= buttons_top - kToleranceM, (what + ": text over the buttons").c_str());
    }
  }
  // The labels, button after button, each inside its own.
  std::size_t g = text_glyphs;
  for (std::size_t b = 0; b < p.buttons().size(); ++b) {
    QVERIFY2(inside(inner, p.buttons()[b].min_local_m) && inside(inner, p.buttons()[b].max_local_m),
             (what + ": a button outside the margins").c_str());
    if (b > 0)
      QVERIFY(p.buttons()[b].min_local_m.x > p.buttons()[b - 1].max_local_m.x);
    for (std::size_t k = 0; k < p.content().answers[b].size(); ++k, ++g)
      for (const glm::vec2 c : corners(p, list.glyphs[g]))
        QVERIFY2(inside(p.buttons()[b], c), (what + ": a label outside its button").c_str());
  }
  // No line wider than the board's inner width.
  const float cell_w = Panel::kTextCellM * kCellWidth / kCellHeight;
  for (const std::string& line : p.text_lines())
    QVERIFY(static_cast<float>(line.size()) * cell_w <=
            inner.max_local_m.x - inner.min_local_m.x + kToleranceM);
}

}  // namespace

class TestQuestionnairePanel : public QObject {
  Q_OBJECT
 private slots:
  void every_item_of_every_instrument_fits();
  void a_form_stays_in_place_and_shows_the_chosen_point();
};

void TestQuestionnairePanel::every_item_of_every_instrument_fits() {
  const instruments::Catalogue c = catalogue();
  const PanelPlacement placement = place_panel_before({0.0f, 1.2f, 0.0f}, {0.0f, 0.0f, -1.0f});
  int pages = 0;
  int texts = 0;
  std::size_t longest = 0;
  for (const instruments::Instrument& instrument : c.all()) {
    for (const std::string& language : languages(c)) {
      auto form = games::QuestionnaireForm::create(instrument, language);
      if (form) {
        // Every page as the patient sees it, confirming the lowest point each time.
        games::QuestionnaireForm f = std::move(form).value();
        while (!f.complete()) {
          const games::FormPage& page = f.page();
          longest = std::max(longest, page.text.size());
          const Panel panel(
              PanelContent{page.title, page.text, page.notes, page.buttons, page.selected},
              placement);
          check_layout(panel, instrument.id + " " + language + " item " +
                                  std::to_string(f.current_item() + 1));
          ++pages;
          f.apply({games::FormAction::Kind::kPress, 0});
          f.apply({games::FormAction::Kind::kPress, static_cast<int>(page.buttons.size()) - 1});
        }
        continue;
      }
      for (const instruments::Item& item : instrument.items) {
        const Panel panel(PanelContent{"", instrument.text(language, item.id), {}, {}, -1},
                          placement);
        check_layout(panel, instrument.id + " " + language + " " + item.id);
        ++texts;
      }
    }
  }
  // VEQ, AEQ, SUS, IMI in four languages at least; the clinical scales' items as texts.
  QVERIFY(pages >= 4 * (12 + 16 + 10 + 23));
  QVERIFY(texts > 0);
  QVERIFY(longest > 60);  // the long items did wrap
}

void TestQuestionnairePanel::a_form_stays_in_place_and_shows_the_chosen_point() {
  const instruments::Catalogue c = catalogue();
  auto form = games::QuestionnaireForm::create(*c.find("sus"), "en");
  QVERIFY(form);
  games::QuestionnaireForm f = std::move(form).value();
  QuestionPanel q;
  games::Scene scene;
  scene.form = f.page();
  q.follow(scene, {0, 1.2f, 0}, {0, 0, -1});
  QVERIFY(q.panel() != nullptr && q.form() != nullptr);
  QCOMPARE(q.panel()->buttons().size(), std::size_t{6});  // 1..5, then OK
  const int serial = q.serial();
  const glm::vec3 placed = q.panel()->placement().centre_world_m;
  f.apply({games::FormAction::Kind::kPress, 3});
  scene.form = f.page();
  q.follow(scene, {0.3f, 1.4f, 0}, {1, 0, 0});  // the patient looked away
  QCOMPARE(q.serial(), serial);                 // the same item
  QCOMPARE(q.panel()->placement().centre_world_m, placed);
  DrawList list;
  q.panel()->append(list, -1);
  for (int b = 0; b < 6; ++b)
    QCOMPARE(list.solids[static_cast<std::size_t>(1 + b)].colour == palette::kButtonChosen, b == 3);
  f.apply({games::FormAction::Kind::kPress, 5});
  scene.form = f.page();
  q.follow(scene, {0.3f, 1.4f, 0}, {1, 0, 0});
  QCOMPARE(q.serial(), serial + 1);  // the next item, on the same spot
  QCOMPARE(q.panel()->placement().centre_world_m, placed);
  QCOMPARE(q.panel()->content().title, std::string("Item 2 of 10"));
  scene.form.reset();
  q.follow(scene, {0, 1.2f, 0}, {0, 0, -1});
  QVERIFY(q.panel() == nullptr && q.form() == nullptr);
}

QTEST_APPLESS_MAIN(TestQuestionnairePanel)
#include "test_questionnaire_panel.moc"
