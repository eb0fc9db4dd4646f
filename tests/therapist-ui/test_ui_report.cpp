// The progress report's gathering (report/report_model.h) on a demonstration clinic,
// against the repositories read and filtered here by brute force: the period's sessions
// (inclusive at both ends, nothing outside), each session's trial count, successes and
// mean metrics, the JND runs with each sign's answers, the scores with their history in
// time order, the name only when identified; bad requests refused; no painting needed.

#include <QtTest>

#include <cmath>
#include <map>
#include <random>

#include "egoreach/db/assessments.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"
#include "report/report_chart.h"
#include "report/report_model.h"
#include "ui_test_support.h"

using namespace egoreach;

class TestUiReport : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void sessions_of_the_period_with_their_trials();
  void jnds_and_scores_of_the_period();
  void name_only_when_identified();
  void bad_requests_are_refused();
  void chart_ticks_are_round_and_cover_the_data();

 private:
  report::ReportRequest request(QDate from, QDate to) const {
    report::ReportRequest r;
    r.patient_id = patient_;
    r.from = from;
    r.to = to;
    return r;
  }
  QTemporaryDir dir_;
  std::optional<db::Database> database_;
  std::int64_t patient_ = 0;
  const db::Principal who_ = db::Principal::local_operator();
  std::vector<db::Session> sessions_;  // oldest first
};

void TestUiReport::initTestCase() {
  QVERIFY(dir_.isValid());
  auto demo = ui::testing::demo_database(dir_.filePath(QStringLiteral("clinic.sqlite")), 1, 6, 5);
  QVERIFY(demo);
  database_.emplace(std::move(demo->database));
  patient_ = demo->patient_ids.front();
  auto sessions = db::SessionRepository(*database_).list_for_patient(who_, patient_);
  QVERIFY(sessions);
  sessions_ = sessions.value();
  std::sort(sessions_.begin(), sessions_.end(),
            [](const auto& a, const auto& b) { return a.started_at_ms < b.started_at_ms; });
  QVERIFY(sessions_.size() >= 6);
}

void TestUiReport::sessions_of_the_period_with_their_trials() {
  auto trials = db::TrialRepository(*database_).list_for_patient(who_, patient_);
  QVERIFY(trials);
  const auto day = [](std::int64_t ms) { return QDateTime::fromMSecsSinceEpoch(ms).date(); };
  // Every period bounded by two sessions' days, and the whole record.
  for (std::size_t first = 0; first < sessions_.size(); ++first) {
    for (std::size_t last = first; last < sessions_.size(); ++last) {
      const QDate from = day(sessions_[first].started_at_ms);
      const QDate to = day(sessions_[last].started_at_ms);
      auto model = report::gather_report(*database_, who_, request(from, to));
      QVERIFY2(model, model ? "" : model.error().c_str());
      std::vector<std::int64_t> expected;
      for (const db::Session& s : sessions_) {
        if (day(s.started_at_ms) >= from && day(s.started_at_ms) <= to)
          expected.push_back(s.id);
      }
      QCOMPARE(model.value().sessions.size(), expected.size());
      for (std::size_t i = 0; i < expected.size(); ++i) {
        const report::ReportSession& got = model.value().sessions[i];
        QCOMPARE(got.session.id, expected[i]);
        int n = 0, successes = 0, timed = 0;
        double time = 0.0, gain = 0.0;
        for (const db::Trial& t : trials.value()) {
          if (t.record.session_id != expected[i])
            continue;
          ++n;
          successes += t.record.success ? 1 : 0;
          gain += t.record.gain_db;
          if (t.record.movement_time_s) {
            time += *t.record.movement_time_s;
            ++timed;
          }
        }
        QCOMPARE(got.trials, n);
        QCOMPARE(got.successes, successes);
        QVERIFY(got.gain_db);
        QVERIFY(std::abs(*got.gain_db - (got.session.gain_db ? *got.session.gain_db : gain / n)) <
                1e-9);
        if (timed > 0) {
          QVERIFY(got.movement_time_s);
          QVERIFY(std::abs(*got.movement_time_s - time / timed) < 1e-9);
        }
      }
    }
  }
  // The day before the first session and after the last: none.
  auto before = report::gather_report(
      *database_, who_,
      request(QDate(2000, 1, 1), day(sessions_.front().started_at_ms).addDays(-1)));
  QVERIFY(before);
  QVERIFY(before.value().sessions.empty());
}

void TestUiReport::jnds_and_scores_of_the_period() {
  const QDate from = QDate::currentDate().addYears(-1);
  const QDate to = QDate::currentDate().addDays(1);
  auto model = report::gather_report(*database_, who_, request(from, to));
  QVERIFY(model);
  auto runs = db::StaircaseRunRepository(*database_).list_for_patient(who_, patient_);
  QVERIFY(runs);
  QCOMPARE(model.value().jnds.size(), runs.value().size());
  for (const report::ReportJnd& j : model.value().jnds) {
    const auto run = std::find_if(runs.value().begin(), runs.value().end(),
                                  [&](const auto& r) { return r.created_at_ms == j.at_ms; });
    QVERIFY(run != runs.value().end());
    QCOMPARE(j.stored_jnd_db, run->data.jnd_db);
    int amplify = 0, hinder = 0;  // 0 dB answers count for both signs
    for (const db::StaircaseStep& s : run->data.steps) {
      amplify += s.level_db >= 0.0 ? 1 : 0;
      hinder += s.level_db <= 0.0 ? 1 : 0;
    }
    QCOMPARE(j.amplify.answers, amplify);
    QCOMPARE(j.hinder.answers, hinder);
    QCOMPARE(j.amplify.jnd_db.has_value(), amplify > 0);
  }

  auto questionnaires = db::QuestionnaireRepository(*database_).list_for_patient(who_, patient_);
  auto assessments = db::AssessmentRepository(*database_).list_for_patient(who_, patient_);
  QVERIFY(questionnaires && assessments);
  std::size_t histories = 0;
  for (const report::ReportInstrument& in : model.value().instruments) {
    QVERIFY(!in.title.isEmpty());
    QVERIFY(in.title != QString::fromStdString(in.id));  // the catalogue's title
    QVERIFY(!in.version.empty());
    for (std::size_t i = 1; i < in.history.size(); ++i)
      QVERIFY(in.history[i - 1].at_ms <= in.history[i].at_ms);
    QCOMPARE(in.clinical, !in.side.isEmpty());
    QCOMPARE(in.clinical, !in.range.isEmpty());
    histories += in.history.size();
  }
  QCOMPARE(histories, questionnaires.value().size() + assessments.value().size());
  // Questionnaires come before the clinical scales.
  const auto& all = model.value().instruments;
  QVERIFY(std::is_partitioned(all.begin(), all.end(), [](const auto& in) { return !in.clinical; }));
  QVERIFY(!model.value().programs.empty());
}

void TestUiReport::name_only_when_identified() {
  db::PatientRepository patients(*database_);
  auto patient = patients.get(who_, patient_);
  QVERIFY(patient);
  db::PatientData data = patient.value().data;
  data.full_name = "Jeanne Exemple-Martin";
  QVERIFY(patients.update(who_, patient_, data));
  report::ReportRequest r = request(QDate(2020, 1, 1), QDate::currentDate());
  auto hidden = report::gather_report(*database_, who_, r);
  QVERIFY(hidden);
  QVERIFY(!hidden.value().full_name);
  QCOMPARE(hidden.value().pseudonym, data.pseudonym);
  r.identified = true;
  auto shown = report::gather_report(*database_, who_, r);
  QVERIFY(shown);
  QCOMPARE(shown.value().full_name, data.full_name);
}

void TestUiReport::bad_requests_are_refused() {
  auto reversed =
      report::gather_report(*database_, who_, request(QDate(2026, 5, 2), QDate(2026, 5, 1)));
  QVERIFY(!reversed);
  QVERIFY2(QString::fromStdString(reversed.error()).contains(QStringLiteral("2026-05-02")),
           reversed.error().c_str());
  QVERIFY(!report::gather_report(*database_, who_, request(QDate(), QDate(2026, 5, 1))));
  report::ReportRequest unknown = request(QDate(2020, 1, 1), QDate(2026, 5, 1));
  unknown.patient_id = 999999;
  QVERIFY(!report::gather_report(*database_, who_, unknown));
  db::Principal kiosk;
  kiosk.role = db::Role::kPatientKiosk;
  kiosk.patient_id = patient_;
  QVERIFY(!report::gather_report(*database_, kiosk, request(QDate(2020, 1, 1), QDate(2026, 5, 1))));
}

// Over ranges from 1e-3 to 1e4 wide, anywhere from -1e4 to 1e4: the ticks start at or
// below the low end and end at or above the high end, are evenly spaced by 1, 2 or 5 x
// 10^k, and are neither too few nor too many for the five asked.
void TestUiReport::chart_ticks_are_round_and_cover_the_data() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> where(-1e4, 1e4), width_exp(-3.0, 4.0);
  for (int i = 0; i < 20000; ++i) {
    const double low = where(rng);
    const double high = low + std::pow(10.0, width_exp(rng));
    const std::vector<double> ticks = report::round_ticks(low, high, 5);
    QVERIFY(ticks.size() >= 3 && ticks.size() <= 12);
    const double step = ticks[1] - ticks[0];
    QVERIFY(ticks.front() <= low + step * 1e-6 && ticks.front() > low - step);
    QVERIFY(ticks.back() >= high - step * 1e-6 && ticks.back() < high + step);
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    QVERIFY2(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
                 std::abs(mantissa - 5) < 1e-6,
             qPrintable(QString::number(step)));
    for (std::size_t k = 1; k < ticks.size(); ++k)
      QVERIFY(std::abs(ticks[k] - ticks[k - 1] - step) < step * 1e-6);
    QVERIFY(std::abs(std::remainder(ticks.front(), step)) < step * 1e-6);
  }
}

QTEST_GUILESS_MAIN(TestUiReport)
#include "test_ui_report.moc"
