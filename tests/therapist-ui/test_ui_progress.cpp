// Progress charts (values against the trials stored, one click to a session) and the
// session page (its trials and the selected trial's hand paths).

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QScatterSeries>
#include <QtTest>

#include "egoreach/db/calibrations.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "progress/progress_page.h"
#include "sessions/session_page.h"
#include "sessions/trial_table_model.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

constexpr std::int64_t kDay_ms = 86'400'000;
constexpr std::int64_t kStart_ms = 1'750'000'000'000;

struct StoredSession {
  std::int64_t id = 0;
  double mean_gain_db = 0.0;
  double success_rate = 0.0;
  double mean_sparc = 0.0;
};

// A session of `gains.size()` trials, every third one missed, SPARC -1.5 - 0.1 * i.
StoredSession store_session(const TestClinic& clinic, int day, const std::vector<double>& gains) {
  db::SessionRepository sessions(clinic.database());
  auto running = sessions.start(clinic.therapist, clinic.patient_id, std::nullopt, "reaching",
                                kStart_ms + day * kDay_ms);
  if (!running)
    qFatal("%s", running.error().c_str());
  StoredSession out;
  out.id = running.value().id;
  int successes = 0;
  for (std::size_t i = 0; i < gains.size(); ++i) {
    db::TrialRecord t;
    t.session_id = out.id;
    t.trial_index = static_cast<int>(i);
    t.started_at_ms = kStart_ms + day * kDay_ms + static_cast<std::int64_t>(i) * 5000;
    t.ended_at_ms = t.started_at_ms + 2000;
    t.gain_db = gains[i];
    t.success = i % 3 != 2;
    t.movement_time_s = 1.0 + 0.1 * static_cast<double>(i);
    t.peak_speed_m_s = 0.5;
    t.path_length_ratio = 1.2;
    t.sparc = -1.5 - 0.1 * static_cast<double>(i);
    // A displayed path of 3 samples, rising 10 cm while moving 20 cm forward.
    t.details_json = R"({"handedness":"right","displayed_hand":{"time_s":[0,0.5,1],)"
                     R"("palm_world_m":[[0,1,0],[0,1.05,0.1],[0,1.1,0.2]]}})";
    if (auto id = db::TrialRepository(clinic.database()).commit(clinic.therapist, t); !id)
      qFatal("%s", id.error().c_str());
    successes += t.success ? 1 : 0;
    out.mean_gain_db += gains[i] / static_cast<double>(gains.size());
    out.mean_sparc += *t.sparc / static_cast<double>(gains.size());
  }
  out.success_rate = static_cast<double>(successes) / static_cast<double>(gains.size());
  if (Status s = sessions.finish(clinic.therapist, running.value(), db::SessionStatus::kCompleted);
      !s)
    qFatal("%s", s.error().c_str());
  return out;
}

QList<QPointF> points(QChartView* view, int series) {
  return static_cast<QXYSeries*>(view->chart()->series().at(series))->points();
}

}  // namespace

class TestUiProgress : public QObject {
  Q_OBJECT

 private slots:
  void charts_show_each_sessions_means_and_the_jnd() {
    TestClinic clinic;
    const std::vector<StoredSession> stored = {store_session(clinic, 0, {1.0, 1.0, 2.5}),
                                               store_session(clinic, 2, {2.0, 2.0, 2.0, 2.0}),
                                               store_session(clinic, 5, {0.5, -0.5})};
    db::CalibrationData cal{clinic.patient_id,           0.4, 0.6, 0.6, 1.6, 3.25, "",
                            calibration::Censoring::none};
    QVERIFY(db::CalibrationRepository(clinic.database())
                .create(clinic.therapist, cal, kStart_ms + kDay_ms));
    const DashboardContext context = clinic.context(clinic.therapist);
    ProgressPage page(context);
    page.show_patient(clinic.patient_id);
    const auto& charts = page.charts();
    QCOMPARE(charts.size(), std::size_t{6});
    // Chart 0: gain (line, dots), then JND (steps, dots).
    const QList<QPointF> gain = points(charts[0], 1);
    const QList<QPointF> success = points(charts[1], 1);
    const QList<QPointF> sparc = points(charts[4], 1);
    QCOMPARE(gain.size(), 3);
    for (int i = 0; i < 3; ++i) {
      const double day_ms = static_cast<double>(kStart_ms + std::array{0, 2, 5}[i] * kDay_ms);
      QCOMPARE(gain[i].x(), day_ms);
      QVERIFY(std::abs(gain[i].y() - stored[i].mean_gain_db) < 1e-9);
      QVERIFY(std::abs(success[i].y() - 100.0 * stored[i].success_rate) < 1e-9);
      QVERIFY(std::abs(sparc[i].y() - stored[i].mean_sparc) < 1e-9);
    }
    const QList<QPointF> jnd = points(charts[0], 3);
    QCOMPARE(jnd.size(), 1);
    QCOMPARE(jnd[0].y(), 3.25);
    // A click near a session's point opens that session.
    QCOMPARE(page.session_near(gain[1].x() + 3600.0 * 1000), stored[1].id);
    QSignalSpy opened(&page, &ProgressPage::session_opened);
    auto* dots = static_cast<QScatterSeries*>(charts[1]->chart()->series().at(1));
    emit dots->clicked(success[2]);
    QCOMPARE(opened.count(), 1);
    QCOMPARE(opened.front().front().value<std::int64_t>(), stored[2].id);
  }

  void a_patient_without_sessions_gets_empty_charts() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    ProgressPage page(context);
    page.show_patient(clinic.patient_id);
    QCOMPARE(points(page.charts()[0], 1).size(), 0);
    QCOMPARE(page.session_near(0.0), std::int64_t{0});
  }

  void session_page_lists_the_trials_and_the_displayed_path() {
    TestClinic clinic;
    const StoredSession s = store_session(clinic, 0, {1.0, 2.0, 3.0});
    const DashboardContext context = clinic.context(clinic.therapist);
    SessionPage page(context);
    page.show_session(s.id);
    QCOMPARE(page.trials()->rowCount(), 3);
    QCOMPARE(page.trials()->index(2, TrialTableModel::kGain).data().toString(),
             QStringLiteral("+3.0 dB (×2.00)"));
    QCOMPARE(page.trials()->index(2, TrialTableModel::kSuccess).data().toString(),
             TrialTableModel::tr("missed"));
    // No motion recording was stored; the displayed path has its 3 samples.
    QCOMPARE(page.real_path_points(), 0);
    QCOMPARE(page.displayed_path_points(), 3);
  }
};

QTEST_MAIN(TestUiProgress)
#include "test_ui_progress.moc"
