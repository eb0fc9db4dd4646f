// The patient list (model/view, search, sort), the patient form's validation and the
// patient overview.

#include <cmath>

#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QTableView>
#include <QtTest>

#include "egoreach/db/calibrations.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "patients/patient_filter_model.h"
#include "patients/patient_form.h"
#include "patients/patient_list_model.h"
#include "patients/patient_list_page.h"
#include "patients/patient_page.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

std::size_t patient_count(const TestClinic& clinic) {
  return db::PatientRepository(clinic.database()).list(clinic.therapist).value().size();
}

}  // namespace

class TestUiPatients : public QObject {
  Q_OBJECT

 private slots:
  void list_searches_pseudonyms_ignoring_case_and_sorts_by_column() {
    TestClinic clinic;
    for (const char* name : {"Alpha-7", "beta-12", "ALPHA-3", "gamma"}) {
      db::PatientData p;
      p.pseudonym = name;
      QVERIFY(db::PatientRepository(clinic.database()).create(clinic.therapist, p));
    }
    const DashboardContext context = clinic.context(clinic.therapist);
    PatientListPage page(context);
    QAbstractItemModel* view_model = page.table()->model();
    QCOMPARE(view_model->rowCount(), 5);
    page.set_search(QStringLiteral("alpha"));
    QCOMPARE(view_model->rowCount(), 2);
    QStringList shown;
    for (int r = 0; r < view_model->rowCount(); ++r)
      shown << view_model->index(r, PatientListModel::kPseudonym).data().toString();
    QCOMPARE(shown, (QStringList{"ALPHA-3", "Alpha-7"}));  // sorted, case-insensitive
    page.set_search(QStringLiteral("  "));
    QCOMPARE(view_model->rowCount(), 5);
    page.set_search(QStringLiteral("zzz"));
    QCOMPARE(view_model->rowCount(), 0);
    page.set_search(QString());
    page.table()->sortByColumn(PatientListModel::kPseudonym, Qt::DescendingOrder);
    QCOMPARE(view_model->index(0, 0).data().toString(), QStringLiteral("PT-0001"));
    // Opening the current row gives that patient's id.
    QSignalSpy opened(&page, &PatientListPage::patient_opened);
    page.table()->setCurrentIndex(view_model->index(0, 0));
    emit page.table()->activated(view_model->index(0, 0));
    QCOMPARE(opened.count(), 1);
    QCOMPARE(opened.front().front().value<std::int64_t>(), clinic.patient_id);
  }

  void sort_keys_order_numbers_and_dates_as_numbers() {
    PatientListModel model;
    model.set_patients({{1, "a", "left", 10, 3'000},
                        {2, "b", "right", 9, std::nullopt},
                        {3, "c", "none", 100, 2'000}});
    PatientFilterModel filter;
    filter.setSourceModel(&model);
    filter.sort(PatientListModel::kSessions, Qt::AscendingOrder);
    QCOMPARE(filter.index(0, 0).data().toString(), QStringLiteral("b"));  // 9 < 10 < 100
    QCOMPARE(filter.index(2, 0).data().toString(), QStringLiteral("c"));
    filter.sort(PatientListModel::kLastSession, Qt::AscendingOrder);
    QCOMPARE(filter.index(0, 0).data().toString(), QStringLiteral("b"));  // never first
    QCOMPARE(filter.index(1, 0).data().toString(), QStringLiteral("c"));
  }

  void every_invalid_field_is_refused_next_to_it_and_nothing_is_stored() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    const std::size_t before = patient_count(clinic);
    struct Case {
      const char* field;
      QString pseudonym, birth_year, height;
    };
    const QString ok_name = QStringLiteral("NEW-1");
    const std::vector<Case> cases = {
        {"pseudonym", QString(), QString(), QString()},
        {"pseudonym", QStringLiteral("   "), QString(), QString()},
        {"pseudonym", QString(65, QLatin1Char('x')), QString(), QString()},
        {"pseudonym", QString(33, QChar(0xe9)), QString(), QString()},   // 66 bytes of UTF-8
        {"pseudonym", QStringLiteral("PT-0001"), QString(), QString()},  // already used
        {"birth_year", ok_name, QStringLiteral("nineteen"), QString()},
        {"birth_year", ok_name, QStringLiteral("1899"), QString()},
        {"birth_year", ok_name, QStringLiteral("2101"), QString()},
        {"birth_year", ok_name, QStringLiteral("1950.5"), QString()},
        {"height", ok_name, QString(), QStringLiteral("tall")},
        {"height", ok_name, QString(), QStringLiteral("0.49")},
        {"height", ok_name, QString(), QStringLiteral("0.5")},  // the bounds are excluded
        {"height", ok_name, QString(), QStringLiteral("2.5")},
        {"height", ok_name, QString(), QStringLiteral("2.51")},
        {"height", ok_name, QString(), QStringLiteral("172")},  // centimetres, not metres
        {"height", ok_name, QString(), QStringLiteral("nan")},
        {"height", ok_name, QString(), QStringLiteral("inf")},
    };
    for (const Case& c : cases) {
      PatientForm form(context, std::nullopt);
      form.pseudonym_field()->setText(c.pseudonym);
      form.birth_year_field()->setText(c.birth_year);
      form.height_field()->setText(c.height);
      QVERIFY2(!form.save(), c.field);
      QVERIFY2(
          !form.errors().message(QString::fromLatin1(c.field)).isEmpty(),
          qPrintable(
              QStringLiteral("%1 '%2%3%4'").arg(c.field, c.pseudonym, c.birth_year, c.height)));
      // Only that field is blamed.
      for (const char* other : {"pseudonym", "birth_year", "height"}) {
        if (std::string(other) != c.field)
          QVERIFY(form.errors().message(QString::fromLatin1(other)).isEmpty());
      }
      QCOMPARE(patient_count(clinic), before);
    }
  }

  void a_valid_form_stores_exactly_what_was_typed_and_edits_it() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    PatientForm form(context, std::nullopt);
    form.pseudonym_field()->setText(QStringLiteral("  NEW-2 "));
    form.birth_year_field()->setText(QStringLiteral("1900"));
    form.height_field()->setText(QStringLiteral("2.49"));
    QVERIFY(form.save());
    QVERIFY(form.errors().empty());
    auto stored =
        db::PatientRepository(clinic.database()).get(clinic.therapist, *form.patient_id());
    QVERIFY(stored);
    QCOMPARE(stored.value().data.pseudonym, std::string("NEW-2"));
    QCOMPARE(*stored.value().data.birth_year, 1900);
    QCOMPARE(*stored.value().data.height_m, 2.49);
    QVERIFY(!stored.value().data.full_name);

    PatientForm edit(context, *form.patient_id());
    QCOMPARE(edit.pseudonym_field()->text(), QStringLiteral("NEW-2"));
    edit.height_field()->setText(QStringLiteral("oops"));
    QVERIFY(!edit.save());
    QCOMPARE(*db::PatientRepository(clinic.database())
                  .get(clinic.therapist, *form.patient_id())
                  .value()
                  .data.height_m,
             2.49);
    edit.height_field()->setText(QStringLiteral("0.51"));
    edit.birth_year_field()->clear();
    QVERIFY(edit.save());
    stored = db::PatientRepository(clinic.database()).get(clinic.therapist, *form.patient_id());
    QCOMPARE(*stored.value().data.height_m, 0.51);
    QVERIFY(!stored.value().data.birth_year);
  }

  void every_invalid_body_dimension_is_refused_next_to_it_and_nothing_is_stored() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    const std::size_t before = patient_count(clinic);
    struct Case {
      const char* field;
      QString height, shoulders, upper_arm, forearm;
    };
    const QString h = QStringLiteral("1.64"), sw = QStringLiteral("0.38"),
                  ua = QStringLiteral("0.30"), fa = QStringLiteral("0.24");
    const std::vector<Case> cases = {
        {"height", QString(), sw, ua, fa},  // a measured body needs its height
        {"shoulder_width", h, QString(), ua, fa},
        {"shoulder_width", h, QStringLiteral("wide"), ua, fa},
        {"shoulder_width", h, QStringLiteral("0.15"), ua, fa},  // bounds excluded
        {"shoulder_width", h, QStringLiteral("38"), ua, fa},    // centimetres
        {"upper_arm", h, sw, QStringLiteral("0.1"), fa},
        {"upper_arm", h, sw, QStringLiteral("0.55"), fa},
        {"upper_arm", h, sw, QStringLiteral("nan"), fa},
        {"forearm", h, sw, ua, QStringLiteral("0.08")},
        {"forearm", h, sw, ua, QStringLiteral("0.45")},
        {"forearm", h, sw, ua, QStringLiteral("-0.2")},
    };
    for (const Case& c : cases) {
      PatientForm form(context, std::nullopt);
      form.pseudonym_field()->setText(QStringLiteral("NEW-BODY"));
      form.body_source_field()->setCurrentIndex(
          form.body_source_field()->findData(QStringLiteral("tape")));
      form.height_field()->setText(c.height);
      form.shoulder_width_field()->setText(c.shoulders);
      form.upper_arm_field()->setText(c.upper_arm);
      form.forearm_field()->setText(c.forearm);
      QVERIFY2(!form.save(), c.field);
      QVERIFY2(!form.errors().message(QString::fromLatin1(c.field)).isEmpty(), c.field);
      for (const char* other : {"height", "shoulder_width", "upper_arm", "forearm"}) {
        if (std::string(other) != c.field)
          QVERIFY2(form.errors().message(QString::fromLatin1(other)).isEmpty(), other);
      }
      QCOMPARE(patient_count(clinic), before);
    }
    // A calibration body without a recording read is refused next to the recording.
    PatientForm form(context, std::nullopt);
    form.pseudonym_field()->setText(QStringLiteral("NEW-BODY"));
    form.body_source_field()->setCurrentIndex(
        form.body_source_field()->findData(QStringLiteral("calibration")));
    QVERIFY(!form.save());
    QVERIFY(!form.errors().message(QStringLiteral("body_calibration_file")).isEmpty());
    // A file that is no recording: refused under its field, naming the file and line.
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("pose.bvh"));
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("HIERARCHY\nROOT Hips\n{\n  OOPS\n");
    file.close();
    QVERIFY(!form.read_calibration(bad));
    const QString message = form.errors().message(QStringLiteral("body_calibration_file"));
    QVERIFY2(message.contains(QStringLiteral("pose.bvh:")), qPrintable(message));
    QVERIFY(!form.save());
    QCOMPARE(patient_count(clinic), before);
  }

  void a_measured_body_is_stored_shown_and_edited() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    PatientForm form(context, clinic.patient_id);
    form.body_source_field()->setCurrentIndex(
        form.body_source_field()->findData(QStringLiteral("tape")));
    form.height_field()->setText(QStringLiteral("1.64"));
    form.shoulder_width_field()->setText(QStringLiteral("0.375"));
    form.upper_arm_field()->setText(QStringLiteral("0.305"));
    form.forearm_field()->setText(QStringLiteral("0.245"));
    QVERIFY(form.save());
    const db::PatientData d = db::PatientRepository(clinic.database())
                                  .get(clinic.therapist, clinic.patient_id)
                                  .value()
                                  .data;
    QCOMPARE(d.body_source, std::string("tape"));
    QCOMPARE(*d.shoulder_width_m, 0.375);
    QCOMPARE(*d.upper_arm_m, 0.305);
    QCOMPARE(*d.forearm_m, 0.245);
    PatientPage page(context);
    page.show_patient(clinic.patient_id);
    QVERIFY2(page.body_text().contains(QStringLiteral("measured with a tape")) &&
                 page.body_text().contains(QStringLiteral("0.375")),
             qPrintable(page.body_text()));
    // Back to the default body: the lengths are dropped, and the page says so.
    PatientForm edit(context, clinic.patient_id);
    QCOMPARE(edit.shoulder_width_field()->text(), QStringLiteral("0.375"));
    edit.body_source_field()->setCurrentIndex(
        edit.body_source_field()->findData(QStringLiteral("none")));
    QVERIFY(edit.save());
    QVERIFY(!db::measured_body(db::PatientRepository(clinic.database())
                                   .get(clinic.therapist, clinic.patient_id)
                                   .value()
                                   .data));
    page.show_patient(clinic.patient_id);
    QVERIFY2(page.body_text().contains(QStringLiteral("default body of a 1.64 m")),
             qPrintable(page.body_text()));
  }

  void archiving_hides_the_patient_until_restored() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    PatientListPage list(context);
    QCOMPARE(list.table()->model()->rowCount(), 1);
    PatientPage page(context);
    page.show_patient(clinic.patient_id);
    QVERIFY(!page.archived());
    QVERIFY(page.toggle_archived(false));
    QVERIFY(page.archived());
    list.reload();
    QCOMPARE(list.table()->model()->rowCount(), 0);
    list.set_scope(db::PatientListScope::kArchived);
    QCOMPARE(list.table()->model()->rowCount(), 1);
    QVERIFY(
        list.table()->model()->index(0, 0).data().toString().contains(QStringLiteral("PT-0001")));
    // Still readable, and its record unchanged.
    QVERIFY(db::PatientRepository(clinic.database()).get(clinic.therapist, clinic.patient_id));
    QVERIFY(page.toggle_archived(false));  // restore
    QVERIFY(!page.archived());
    list.set_scope(db::PatientListScope::kActive);
    QCOMPARE(list.table()->model()->rowCount(), 1);
    // A kiosk archives nothing: the page shows the refusal, the patient stays in care.
    const DashboardContext kiosk = clinic.context(clinic.kiosk);
    PatientPage kiosk_page(kiosk);
    kiosk_page.show_patient(clinic.patient_id);
    QVERIFY(!kiosk_page.toggle_archived(false));
    QVERIFY(!db::PatientRepository(clinic.database())
                 .get(clinic.therapist, clinic.patient_id)
                 .value()
                 .archived_at_ms);
  }

  void overview_shows_the_jnd_and_the_gain_the_policy_chooses() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    PatientPage page(context);
    page.show_patient(clinic.patient_id);
    QCOMPARE(page.jnd_text(), PatientPage::tr("Not calibrated yet."));
    // Without a program: a fixed 0 dB.
    QVERIFY2(page.next_gain_text().startsWith(QStringLiteral("0.0 dB")),
             qPrintable(page.next_gain_text()));

    db::CalibrationData cal;
    cal.patient_id = clinic.patient_id;
    cal.shoulder_width_m = 0.4;
    cal.left_arm_length_m = cal.right_arm_length_m = 0.6;
    cal.eye_height_m = 1.6;
    cal.jnd_db = 4.0;
    QVERIFY(db::CalibrationRepository(clinic.database()).create(clinic.therapist, cal));
    db::ProgramData program;
    program.patient_id = clinic.patient_id;
    program.name = "below";
    program.games = {"reaching"};
    program.gain_policy = "below_jnd";
    program.min_gain_db = -3.0;
    program.max_gain_db = 6.0;
    QVERIFY(db::ProgramRepository(clinic.database()).create(clinic.therapist, program));
    page.show_patient(clinic.patient_id);
    QVERIFY2(page.jnd_text().contains(QStringLiteral("+4.0 dB (×2.51)")),
             qPrintable(page.jnd_text()));
    // 80 % of 4 dB is 3.2 dB, but the first session changes at most 1 dB from 0 dB:
    // +1.0 dB, a factor 10^(1/10) = 1.2589.
    QCOMPARE(page.next_gain_text(), QStringLiteral("+1.0 dB (×1.26)"));
  }
};

QTEST_MAIN(TestUiPatients)
#include "test_ui_patients.moc"
