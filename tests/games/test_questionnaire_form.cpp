// A questionnaire answered item by item: every built-in questionnaire's pages carry the
// item's text, its scale's points and anchors and the progress; a chosen point can be
// changed and is recorded only when confirmed; confirm without a choice, presses off the
// page and moves past the scale's ends do nothing; the confirmed answers, over random
// answer sets, are exactly the points pressed, on each item's range; instruments a
// patient cannot answer on a panel are refused, naming them.
#include <QtTest>

#include <random>

#include "egoreach/core/instruments/catalogue.h"
#include "framework/questionnaire_form.h"

using namespace egoreach;
using games::FormAction;
using games::QuestionnaireForm;

namespace {

instruments::Catalogue catalogue() {
  auto loaded = instruments::load_default_catalogue();
  if (!loaded)
    qFatal("%s", loaded.error().c_str());
  return std::move(loaded).value();
}

FormAction press(int button) {
  return {FormAction::Kind::kPress, button};
}
FormAction move(int by) {
  return {FormAction::Kind::kMove, by};
}

}  // namespace

class TestQuestionnaireForm : public QObject {
  Q_OBJECT
 private slots:
  void pages_show_the_definition();
  void an_answer_changes_until_confirmed();
  void random_answers_are_recorded_exactly();
  void what_a_patient_cannot_answer_is_refused();
};

void TestQuestionnaireForm::pages_show_the_definition() {
  const instruments::Catalogue c = catalogue();
  const instruments::Instrument& veq = *c.find("veq");
  auto form = QuestionnaireForm::create(veq, "en");
  QVERIFY(form);
  QuestionnaireForm f = std::move(form).value();
  QCOMPARE(f.item_count(), 12);
  const games::FormPage& page = f.page();
  QCOMPARE(page.title, std::string("Item 1 of 12"));
  QCOMPARE(page.text, veq.texts.at("en").at("ow1"));
  QCOMPARE(page.buttons, (std::vector<std::string>{"1", "2", "3", "4", "5", "6", "7", "OK"}));
  QCOMPARE(page.notes, (std::vector<std::string>{"1 = " + veq.texts.at("en").at("anchor.1"),
                                                 "4 = " + veq.texts.at("en").at("anchor.4"),
                                                 "7 = " + veq.texts.at("en").at("anchor.7")}));
  QCOMPARE(page.selected, -1);
  // Untranslated texts fall back to English; the progress is in the session's language.
  auto french = QuestionnaireForm::create(veq, "fr");
  QVERIFY(french);
  QCOMPARE(french.value().page().text, page.text);
  QCOMPARE(french.value().page().title, std::string("Question 1 sur 12"));
  // AEQ's scale is -3..3.
  auto aeq = QuestionnaireForm::create(*c.find("aeq"), "de");
  QVERIFY(aeq);
  QCOMPARE(aeq.value().page().buttons.front(), std::string("-3"));
  QCOMPARE(aeq.value().page().buttons.size(), std::size_t{8});
  QCOMPARE(aeq.value().page().title, std::string("Frage 1 von 16"));
  // Nothing unconfirmed is shown to the patient.
  for (const std::string& fact : c.find("aeq")->unconfirmed) {
    QVERIFY(aeq.value().page().text.find(fact) == std::string::npos);
    for (const std::string& note : aeq.value().page().notes)
      QVERIFY(note.find(fact) == std::string::npos);
  }
}

void TestQuestionnaireForm::an_answer_changes_until_confirmed() {
  const instruments::Catalogue c = catalogue();
  auto form = QuestionnaireForm::create(*c.find("sus"), "en");
  QVERIFY(form);
  QuestionnaireForm f = std::move(form).value();
  const int ok = 5;
  QVERIFY(!f.apply(press(ok)));  // nothing chosen: confirm does nothing
  QCOMPARE(f.current_item(), 0);
  QVERIFY(!f.apply(press(9)));  // off the page
  QVERIFY(!f.apply(press(-1)));
  QCOMPARE(f.page().selected, -1);
  QVERIFY(!f.apply(press(1)));
  QCOMPARE(f.page().selected, 1);
  const int serial = f.page().serial;
  QVERIFY(!f.apply(press(4)));  // changed
  QCOMPARE(f.page().selected, 4);
  QCOMPARE(f.page().serial, serial);
  QVERIFY(f.answers().empty());
  QVERIFY(f.apply(press(ok)));
  QCOMPARE(f.answers().at("q1"), 5.0);  // the point pressed last: 1 + 4
  QCOMPARE(f.current_item(), 1);
  QCOMPARE(f.page().selected, -1);
  QVERIFY(f.page().serial != serial);
  // Moves: the first chooses the middle, then one point at a time, held at the ends.
  QVERIFY(!f.apply(move(-1)));
  QCOMPARE(f.page().selected, 2);
  for (int i = 0; i < 5; ++i)
    f.apply(move(1));
  QCOMPARE(f.page().selected, 4);
  for (int i = 0; i < 7; ++i)
    f.apply(move(-1));
  QCOMPARE(f.page().selected, 0);
  QVERIFY(f.apply(press(ok)));
  QCOMPARE(f.answers().at("q2"), 1.0);
}

void TestQuestionnaireForm::random_answers_are_recorded_exactly() {
  const instruments::Catalogue c = catalogue();
  std::mt19937 random(7);
  for (const char* id : {"veq", "aeq", "sus", "imi"}) {
    const instruments::Instrument& instrument = *c.find(id);
    for (int run = 0; run < 200; ++run) {
      auto form = QuestionnaireForm::create(instrument, "en");
      QVERIFY(form);
      QuestionnaireForm f = std::move(form).value();
      instruments::Answers expected;
      for (const instruments::Item& item : instrument.items) {
        const int points = item.max - item.min + 1;
        std::uniform_int_distribution<int> point(0, points - 1);
        const int first = point(random);
        const int last = point(random);
        f.apply(press(first));
        f.apply(press(last));
        QVERIFY(f.apply(press(points)));
        expected[item.id] = item.min + last;
      }
      QVERIFY(f.complete());
      QCOMPARE(f.answers(), expected);
      QVERIFY(!f.apply(press(0)));  // complete: nothing more
      QVERIFY(instruments::score_answers(instrument, f.answers()));
    }
  }
}

void TestQuestionnaireForm::what_a_patient_cannot_answer_is_refused() {
  const instruments::Catalogue c = catalogue();
  for (const char* id :
       {"fugl_meyer_ue", "arat", "box_and_block", "detection", "characterisation"}) {
    auto form = QuestionnaireForm::create(*c.find(id), "en");
    QVERIFY2(!form, id);
    QVERIFY(form.error().find(std::string("'") + id + "'") != std::string::npos);
  }
  instruments::Instrument empty;
  empty.id = "empty";
  QVERIFY(!QuestionnaireForm::create(empty, "en"));
}

QTEST_APPLESS_MAIN(TestQuestionnaireForm)
#include "test_questionnaire_form.moc"
