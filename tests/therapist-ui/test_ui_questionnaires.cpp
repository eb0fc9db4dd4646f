// The instrument forms on the real widgets: a therapist enters a Fugl-Meyer assessment
// item by item with its sections live (against sums computed here from the items
// clicked), stored and charted on the progress page; ARAT's credits filled as the scorer
// fills them; every missing answer refused under its item with nothing stored; Box and
// Block stored per hand; a paper questionnaire entered by staff; the clinic's imported
// wording shown in the form and scoring the same.

#include <QAbstractButton>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDateTimeEdit>
#include <QFile>
#include <QLabel>
#include <QRadioButton>
#include <QSpinBox>
#include <QValueAxis>
#include <QXYSeries>
#include <QtTest>

#include <algorithm>
#include <random>
#include <set>
#include <sstream>

#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/instrument_definitions.h"
#include "egoreach/db/questionnaires.h"
#include "main_window.h"
#include "progress/progress_page.h"
#include "questionnaires/instrument_form.h"
#include "questionnaires/item_input.h"
#include "questionnaires/questionnaires_page.h"
#include "questionnaires/score_names.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

// Clicks the radio button of `value` for `item`, as a therapist would.
void click(InstrumentForm* form, const std::string& item, int value) {
  auto* button = form->findChild<QRadioButton*>(QString::fromStdString(item) +
                                                QStringLiteral("_%1").arg(value));
  if (button == nullptr)
    qFatal("no button %s %d", item.c_str(), value);
  // On the indicator: a radio button takes clicks on its circle and text only.
  QTest::mouseClick(button, Qt::LeftButton, {}, QPoint(6, button->height() / 2));
}

std::optional<double> shown(InstrumentForm* form, const std::string& score) {
  const auto scores = form->shown_scores();
  const auto found = scores.find(score);
  return found == scores.end() ? std::nullopt : std::optional<double>(found->second);
}

// The shipped definition of `id` under the official wording, every English text tagged.
std::string official(const std::string& id, const std::string& tag) {
  QFile file(
      QString::fromStdString(instruments::default_instrument_folder() + "/" + id + ".instrument"));
  if (!file.open(QIODevice::ReadOnly))
    qFatal("cannot read %s", id.c_str());
  std::istringstream in(file.readAll().toStdString());
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line == "wording own")
      out += "wording official\n";
    else if (line.rfind("text en ", 0) == 0)
      out += "text en " + line.substr(8, line.find(' ', 8) - 8) + " " + tag + " " +
             line.substr(line.find(' ', 8) + 1) + "\n";
    else
      out += line + "\n";
  }
  return out;
}

// A therapist's window on the questionnaires page of the clinic's patient.
struct TherapistWindow {
  TestClinic clinic;
  MainWindow window{clinic.context(clinic.therapist), TestClinic::cost()};
  QuestionnairesPage* page = nullptr;

  TherapistWindow() {
    window.show();
    if (!window.show_page(QStringLiteral("questionnaires")))
      qFatal("no questionnaires page");
    page = window.questionnaires_page();
  }
};

}  // namespace

class TestUiQuestionnaires : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void a_fugl_meyer_entered_item_by_item_shows_its_sections_and_reaches_the_chart() {
    TherapistWindow t;
    const TestClinic& clinic = t.clinic;
    MainWindow& window = t.window;
    QuestionnairesPage* page = t.page;
    QVERIFY(page->begin_entry("fugl_meyer_ue"));
    InstrumentForm* form = page->form();
    QVERIFY(form);
    // The reference: Fugl-Meyer's sections A (18 items), B (5), C (7), D (3), by the
    // letter each item's id starts with, and the total their sum (0-66).
    const std::vector<instruments::Item>& items = form->instrument().items;
    QCOMPARE(items.size(), std::size_t{33});
    std::map<char, int> sum;
    std::map<char, int> count;
    std::map<char, int> entered;
    for (const instruments::Item& item : items)
      ++count[item.id[0]];
    QCOMPARE(count, (std::map<char, int>{{'a', 18}, {'b', 5}, {'c', 7}, {'d', 3}}));
    const std::map<char, std::string> section = {{'a', "a_shoulder_elbow_forearm"},
                                                 {'b', "b_wrist"},
                                                 {'c', "c_hand"},
                                                 {'d', "d_coordination_speed"}};
    std::mt19937 rng(3);
    std::vector<std::size_t> order(items.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      order[k] = k;
    std::shuffle(order.begin(), order.end(), rng);  // entered in any order
    int total = 0;
    for (std::size_t n = 0; n < order.size(); ++n) {
      const instruments::Item& item = items[order[n]];
      const int value = std::uniform_int_distribution<int>(0, 2)(rng);
      click(form, item.id, value);
      sum[item.id[0]] += value;
      ++entered[item.id[0]];
      total += value;
      for (const auto& [letter, score] : section) {
        if (entered[letter] == count[letter]) {
          QCOMPARE(shown(form, score), std::optional<double>(sum[letter]));
          QVERIFY(form->score_text(score).startsWith(score_name(score) + QStringLiteral(": ") +
                                                     QString::number(sum[letter])));
        } else {
          QVERIFY(!shown(form, score));
        }
      }
      if (n + 1 == order.size())
        QCOMPARE(shown(form, "total"), std::optional<double>(total));
      else
        QVERIFY(!shown(form, "total"));
    }
    QVERIFY(form->score_text("total").contains(QStringLiteral("(0–66)")));
    // An answer cleared: the total disappears, and comes back with the answer.
    const std::string first = items.front().id;
    const int first_value = static_cast<int>(form->answers().at(first));
    QVERIFY(form->set_answer(first, std::nullopt));
    QVERIFY(!shown(form, "total"));
    QVERIFY(form->findChild<QRadioButton*>(QString::fromStdString(first) + QStringLiteral("_0")));
    click(form, first, first_value);
    QCOMPARE(shown(form, "total"), std::optional<double>(total));
    const QString first_text = QString::fromStdString(form->instrument().text("en", first));
    page->side_choice()->setCurrentIndex(page->side_choice()->findData(QStringLiteral("right")));
    const QDateTime when = QDateTime::currentDateTime().addDays(-2);
    page->date_choice()->setDateTime(when);
    QVERIFY2(page->save(), qPrintable(page->problem_text()));
    QCOMPARE(page->form(), nullptr);
    QCOMPARE(page->recorded_count(), 1);

    auto stored = db::AssessmentRepository(clinic.database())
                      .list_for_patient(clinic.therapist, clinic.patient_id);
    QVERIFY(stored);
    QCOMPARE(stored.value().size(), std::size_t{1});
    const db::Assessment& a = stored.value().front();
    QCOMPARE(a.data.score, double(total));
    QCOMPARE(a.data.side, std::string("right"));
    QCOMPARE(a.data.instrument_version, std::string("1.0"));
    QCOMPARE(static_cast<qint64>(a.assessed_at_ms / 1000), when.toMSecsSinceEpoch() / 1000);
    QCOMPARE(db::parse_assessment_items(a.data.items).value().size(), std::size_t{33});

    // The progress page charts its total and sections on the scale's range; a click on a
    // point shows its items.
    QVERIFY(window.show_page(QStringLiteral("progress")));
    ProgressPage* progress = window.progress_page();
    QVERIFY(progress->score_charts().count("fugl_meyer_ue"));
    QChart* chart = progress->score_charts().at("fugl_meyer_ue")->chart();
    std::map<QString, QList<QPointF>> series;
    for (QAbstractSeries* s : chart->series())
      series[s->name()] = static_cast<QXYSeries*>(s)->points();
    QCOMPARE(series.at(score_name("total")).size(), 1);
    QCOMPARE(series.at(score_name("total")).front().y(), double(total));
    QCOMPARE(series.at(score_name("b_wrist")).front().y(), double(sum['b']));
    auto* axis = static_cast<QValueAxis*>(chart->axes(Qt::Vertical).front());
    QCOMPARE(axis->min(), 0.0);
    QCOMPARE(axis->max(), 66.0);
    QVERIFY(progress->open_entry_near("fugl_meyer_ue", series.at(score_name("total")).front().x()));
    QVERIFY(progress->entry_text().contains(first_text + QStringLiteral(": ") +
                                            QString::number(first_value)));
    QVERIFY(progress->entry_text().contains(score_name("total") + QStringLiteral(": ") +
                                            QString::number(total)));

    // And in the progress report: the scale, its side and its total (under "score": the
    // report gives a clinical scale its total), in the model and in the PDF's text.
    const auto report =
        testing::read_report(clinic.database(), clinic.therapist, clinic.patient_id);
    QVERIFY(report);
    const auto scale =
        std::find_if(report->model.instruments.begin(), report->model.instruments.end(),
                     [](const report::ReportInstrument& i) { return i.id == "fugl_meyer_ue"; });
    QVERIFY(scale != report->model.instruments.end());
    QCOMPARE(scale->side, QStringLiteral("right"));
    QCOMPARE(scale->history.size(), std::size_t{1});
    const auto& scores = scale->history.front().scores;
    const auto in_report = std::find_if(scores.begin(), scores.end(),
                                        [](const auto& s) { return s.first == "score"; });
    QVERIFY(in_report != scores.end());
    QCOMPARE(in_report->second, double(total));
    QVERIFY2(report->text.contains(scale->title), qPrintable(report->text.left(3000)));
  }

  void every_missing_answer_is_refused_under_its_item_and_nothing_is_stored() {
    TherapistWindow t;
    const TestClinic& clinic = t.clinic;
    QuestionnairesPage* page = t.page;
    QVERIFY(page->begin_entry("fugl_meyer_ue"));
    InstrumentForm* form = page->form();
    const auto& items = form->instrument().items;
    const std::set<std::string> left_out = {items[3].id, items[20].id, items[32].id};
    for (const instruments::Item& item : items) {
      if (!left_out.count(item.id))
        click(form, item.id, 1);
    }
    QVERIFY(!page->save());
    for (const instruments::Item& item : items) {
      QCOMPARE(form->error_of(item.id).isEmpty(), !left_out.count(item.id));
    }
    QVERIFY(!page->problem_text().isEmpty());
    // Nothing at all answered: refused too.
    page->cancel();
    QVERIFY(page->begin_entry("sus"));
    QVERIFY(!page->save());
    for (const instruments::Item& item : page->form()->instrument().items)
      QVERIFY(!page->form()->error_of(item.id).isEmpty());
    // Box and Block: a hand not entered is refused under its spin box.
    page->cancel();
    QVERIFY(page->begin_entry("box_and_block"));
    auto* right = page->form()->findChild<QSpinBox*>(QStringLiteral("blocks_right"));
    QVERIFY(right);
    QCOMPARE(right->text(), ItemInput::tr("not entered"));
    right->setValue(42);
    QVERIFY(!page->save());
    QVERIFY(!page->form()->error_of("blocks_left").isEmpty());
    QVERIFY(page->form()->error_of("blocks_right").isEmpty());
    QCOMPARE(db::AssessmentRepository(clinic.database())
                 .list_for_patient(clinic.therapist, clinic.patient_id)
                 .value()
                 .size(),
             std::size_t{0});
    QCOMPARE(db::QuestionnaireRepository(clinic.database())
                 .list_for_patient(clinic.therapist, clinic.patient_id)
                 .value()
                 .size(),
             std::size_t{0});
    // Both hands entered: one row per hand, each its own count.
    page->form()->findChild<QSpinBox*>(QStringLiteral("blocks_left"))->setValue(0);
    QCOMPARE(page->form()->shown_scores(),
             (std::map<std::string, double>{{"left", 0.0}, {"right", 42.0}}));
    QVERIFY2(page->save(), qPrintable(page->problem_text()));
    auto rows = db::AssessmentRepository(clinic.database())
                    .list_for_patient(clinic.therapist, clinic.patient_id)
                    .value();
    QCOMPARE(rows.size(), std::size_t{2});
    std::map<std::string, double> by_side;
    for (const db::Assessment& a : rows)
      by_side[a.data.side] = a.data.score;
    QCOMPARE(by_side, (std::map<std::string, double>{{"left", 0.0}, {"right", 42.0}}));
  }

  void arat_credits_show_as_the_scorer_fills_them() {
    TherapistWindow t;
    const TestClinic& clinic = t.clinic;
    QuestionnairesPage* page = t.page;
    QVERIFY(page->begin_entry("arat"));
    InstrumentForm* form = page->form();
    click(form, "grasp2", 1);  // entered before the first item: kept under the credit
    click(form, "grasp1", 3);  // 3 on the hardest item credits the whole subtest
    for (const char* item : {"grasp2", "grasp3", "grasp4", "grasp5", "grasp6"}) {
      QVERIFY2(form->credited(item), item);
      QVERIFY(!form->input(item)->isEnabled() || !form->input(item)->first_control()->isEnabled());
      QVERIFY(form->findChild<QRadioButton*>(QString::fromLatin1(item) + QStringLiteral("_3"))
                  ->isChecked());
    }
    QCOMPARE(shown(form, "grasp"), std::optional<double>(18));
    QCOMPARE(form->answers().count("grasp2"), std::size_t{0});  // not tested: not stored
    click(form, "grasp1", 2);  // the credit goes, the earlier answer is back
    QVERIFY(!form->credited("grasp2"));
    QCOMPARE(form->answers().at("grasp2"), 1.0);
    QVERIFY(!shown(form, "grasp"));
    // 0 on the easiest item credits 0 to the rest; 2 and 0 score 2.
    click(form, "grasp2", 0);
    QCOMPARE(shown(form, "grasp"), std::optional<double>(2));
    for (const char* item : {"grip1", "pinch1", "gross1"})
      click(form, item, 3);
    QCOMPARE(shown(form, "total"), std::optional<double>(2 + 12 + 18 + 9));
    QVERIFY2(page->save(), qPrintable(page->problem_text()));
    auto rows = db::AssessmentRepository(clinic.database())
                    .list_for_patient(clinic.therapist, clinic.patient_id)
                    .value();
    QCOMPARE(rows.size(), std::size_t{1});
    QCOMPARE(rows.front().data.score, 41.0);
    QCOMPARE(rows.front().data.items, std::string("grasp1=2;grasp2=0;grip1=3;gross1=3;pinch1=3"));
  }

  void staff_enter_a_paper_questionnaire_and_the_unconfirmed_is_shown() {
    TherapistWindow t;
    const TestClinic& clinic = t.clinic;
    QuestionnairesPage* page = t.page;
    QVERIFY(page->begin_entry("aeq"));
    auto* note = page->form()->findChild<QLabel*>(QStringLiteral("unconfirmed_note"));
    QVERIFY(note && note->isVisible());
    QVERIFY(note->text().contains(QStringLiteral("which items count in each subscale")));
    QVERIFY(page->form()
                ->score_text("embodiment")
                .contains(InstrumentForm::tr("unconfirmed, see the note above")));
    // SUS (nothing unconfirmed): odd items 4, even items 2 -> 2.5 x (5 x 3 + 5 x 3) = 75.
    page->cancel();
    QVERIFY(page->begin_entry("sus"));
    QVERIFY(!page->form()->findChild<QLabel*>(QStringLiteral("unconfirmed_note")));
    for (int i = 1; i <= 10; ++i)
      click(page->form(), "q" + std::to_string(i), i % 2 == 1 ? 4 : 2);
    QCOMPARE(shown(page->form(), "total"), std::optional<double>(75));
    QVERIFY(!page->form()->score_text("total").contains(
        InstrumentForm::tr("unconfirmed, see the note above")));
    QVERIFY2(page->save(), qPrintable(page->problem_text()));
    auto responses = db::QuestionnaireRepository(clinic.database())
                         .list_for_patient(clinic.therapist, clinic.patient_id)
                         .value();
    QCOMPARE(responses.size(), std::size_t{1});
    QCOMPARE(responses.front().data.scores.at("total"), 75.0);
    QVERIFY(!responses.front().data.session_id);
  }

  void the_imported_wording_shows_in_the_form_and_scores_the_same() {
    TestClinic clinic;
    auto built_in = instruments::load_default_catalogue();
    QVERIFY(built_in);
    QVERIFY(db::InstrumentDefinitionRepository(clinic.database())
                .import(clinic.admin, built_in.value(), official("veq", "OFFICIAL"), "veq.x"));
    MainWindow window(clinic.context(clinic.therapist), TestClinic::cost());
    window.show();
    QVERIFY(window.show_page(QStringLiteral("questionnaires")));
    QuestionnairesPage* page = window.questionnaires_page();
    QVERIFY(page->begin_entry("veq"));
    InstrumentForm* form = page->form();
    QVERIFY(form->instrument().official_wording);
    const std::string ow1 = built_in.value().find("veq")->text("en", "ow1");
    QVERIFY(testing::visible_texts(form).contains(QStringLiteral("OFFICIAL ") +
                                                  QString::fromStdString(ow1)));
    QVERIFY(testing::visible_texts(form).contains(
        InstrumentForm::tr("Official wording of the instrument.")));
    std::mt19937 rng(11);
    instruments::Answers answers;
    for (const instruments::Item& item : form->instrument().items) {
      const int v = std::uniform_int_distribution<int>(1, 7)(rng);
      click(form, item.id, v);
      answers[item.id] = v;
    }
    auto reference = instruments::score_answers(*built_in.value().find("veq"), answers);
    QVERIFY(reference);
    for (const instruments::NamedScore& s : reference.value().scores)
      QCOMPARE(shown(form, s.id), std::optional<double>(s.value));
  }
};

QTEST_MAIN(TestUiQuestionnaires)
#include "test_ui_questionnaires.moc"
