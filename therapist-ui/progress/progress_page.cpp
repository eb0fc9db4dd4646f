#include "progress/progress_page.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <QChart>
#include <QChartView>
#include <QDateTime>
#include <QDateTimeAxis>
#include <QGridLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/trials.h"

namespace egoreach::ui {

namespace {

struct Curve {
  QString name;
  QList<QPointF> points;  // (time ms, value)
  bool steps = false;     // a value that holds until the next one (the JND)
};

struct SessionMetrics {
  double sparc_sum = 0.0;
  int sparc_count = 0;
  double ratio_sum = 0.0;
  int ratio_count = 0;
};

}  // namespace

ProgressPage::ProgressPage(const DashboardContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* layout = new QVBoxLayout(this);
  title_ = page_title();
  layout->addWidget(title_);
  auto* grid = new QGridLayout;
  const QString names[] = {tr("Gain and detection threshold"),
                           tr("Success rate"),
                           tr("Movement time"),
                           tr("Peak speed"),
                           tr("Smoothness (SPARC)"),
                           tr("Path length ratio")};
  for (int i = 0; i < 6; ++i) {
    auto* view = new QChartView;
    view->setObjectName(QStringLiteral("progress_chart_%1").arg(i));
    view->setAccessibleName(names[i]);
    view->setFocusPolicy(Qt::StrongFocus);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(280, 200);
    view->chart()->setTitle(names[i]);
    grid->addWidget(view, i / 3, i % 3);
    views_.push_back(view);
  }
  layout->addLayout(grid, 1);
  problem_ = new QLabel;
  problem_->setWordWrap(true);
  layout->addWidget(problem_);
}

std::int64_t ProgressPage::session_near(double at_ms) const {
  std::int64_t best = 0;
  double best_distance = INFINITY;
  for (const auto& [time, id] : session_times_) {
    if (std::abs(time - at_ms) < best_distance) {
      best_distance = std::abs(time - at_ms);
      best = id;
    }
  }
  return best;
}

void ProgressPage::show_patient(std::int64_t patient_id) {
  const db::Database& database = *context_.database;
  const db::Principal& who = context_.principal;
  problem_->clear();
  session_times_.clear();
  auto patient = db::PatientRepository(database).get(who, patient_id);
  title_->setText(patient ? tr("Progress of %1").arg(qs(patient.value().data.pseudonym))
                          : QString());
  auto progress = db::TrialRepository(database).progress(who, patient_id);
  auto calibrations = db::CalibrationRepository(database).list_for_patient(who, patient_id);
  auto trials = db::TrialRepository(database).list_for_patient(who, patient_id);
  if (!progress || !calibrations || !trials) {
    problem_->setText(qs(!progress       ? progress.error()
                         : !calibrations ? calibrations.error()
                                         : trials.error()));
    return;
  }
  std::map<std::int64_t, SessionMetrics> metrics;
  for (const db::Trial& t : trials.value()) {
    SessionMetrics& m = metrics[t.record.session_id];
    if (t.record.sparc && std::isfinite(*t.record.sparc)) {
      m.sparc_sum += *t.record.sparc;
      ++m.sparc_count;
    }
    if (t.record.path_length_ratio && std::isfinite(*t.record.path_length_ratio)) {
      m.ratio_sum += *t.record.path_length_ratio;
      ++m.ratio_count;
    }
  }

  Curve gain{tr("Gain (dB)"), {}, false};
  Curve jnd{tr("JND (dB)"), {}, true};
  Curve success{tr("Success (%)"), {}, false};
  Curve movement{tr("Movement time (s)"), {}, false};
  Curve speed{tr("Peak speed (m/s)"), {}, false};
  Curve sparc{tr("SPARC"), {}, false};
  Curve ratio{tr("Path length ratio"), {}, false};
  for (const db::SessionProgress& s : progress.value()) {
    if (s.trial_count == 0)
      continue;
    const double t = static_cast<double>(s.started_at_ms);
    session_times_.emplace_back(t, s.session_id);
    if (s.mean_gain_db)
      gain.points << QPointF(t, *s.mean_gain_db);
    success.points << QPointF(t, 100.0 * s.success_rate);
    if (s.mean_movement_time_s)
      movement.points << QPointF(t, *s.mean_movement_time_s);
    if (s.mean_peak_speed_m_s)
      speed.points << QPointF(t, *s.mean_peak_speed_m_s);
    const auto found = metrics.find(s.session_id);
    if (found != metrics.end() && found->second.sparc_count > 0)
      sparc.points << QPointF(t, found->second.sparc_sum / found->second.sparc_count);
    if (found != metrics.end() && found->second.ratio_count > 0)
      ratio.points << QPointF(t, found->second.ratio_sum / found->second.ratio_count);
  }
  for (const db::Calibration& c : calibrations.value()) {
    if (c.data.jnd_db)
      jnd.points << QPointF(static_cast<double>(c.created_at_ms), *c.data.jnd_db);
  }
  std::sort(jnd.points.begin(), jnd.points.end(),
            [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });

  const std::vector<std::vector<const Curve*>> charts = {{&gain, &jnd}, {&success}, {&movement},
                                                         {&speed},      {&sparc},   {&ratio}};
  double first = INFINITY;
  double last = -INFINITY;
  for (const auto& curves : charts) {
    for (const Curve* curve : curves) {
      for (const QPointF& p : curve->points) {
        first = std::min(first, p.x());
        last = std::max(last, p.x());
      }
    }
  }
  if (!std::isfinite(first)) {
    first = 0.0;
    last = 86'400'000.0;
  }
  if (last - first < 3'600'000.0)
    last = first + 3'600'000.0;
  // Room around the first and last points, so that their markers show whole.
  const double pad = 0.04 * (last - first);
  first -= pad;
  last += pad;
  for (std::size_t i = 0; i < charts.size(); ++i) {
    QChart* chart = views_[i]->chart();
    chart->removeAllSeries();
    for (QAbstractAxis* axis : chart->axes())
      chart->removeAxis(axis);
    auto* time_axis = new QDateTimeAxis;
    time_axis->setFormat(QStringLiteral("dd.MM"));
    time_axis->setRange(QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(first)),
                        QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(last)));
    auto* value_axis = new QValueAxis;
    chart->addAxis(time_axis, Qt::AlignBottom);
    chart->addAxis(value_axis, Qt::AlignLeft);
    double low = INFINITY;
    double high = -INFINITY;
    for (const Curve* curve : charts[i]) {
      auto* line = new QLineSeries;
      line->setName(curve->name);
      for (qsizetype k = 0; k < curve->points.size(); ++k) {
        const QPointF& p = curve->points[k];
        if (curve->steps && k > 0)
          line->append(p.x(), curve->points[k - 1].y());
        line->append(p);
        low = std::min(low, p.y());
        high = std::max(high, p.y());
      }
      if (curve->steps && !curve->points.isEmpty())
        line->append(last, curve->points.back().y());
      auto* dots = new QScatterSeries;
      dots->setName(curve->name);
      dots->setMarkerSize(7.0);
      dots->append(curve->points);
      chart->addSeries(line);
      chart->addSeries(dots);
      for (QAbstractSeries* series :
           {static_cast<QAbstractSeries*>(line), static_cast<QAbstractSeries*>(dots)}) {
        series->attachAxis(time_axis);
        series->attachAxis(value_axis);
      }
      chart->legend()->markers(dots).front()->setVisible(false);
      if (!curve->steps)
        connect(dots, &QScatterSeries::clicked, this,
                [this](const QPointF& p) { emit session_opened(session_near(p.x())); });
    }
    if (!std::isfinite(low)) {
      low = 0.0;
      high = 1.0;
    }
    const double margin = std::max(0.1 * (high - low), 0.05 * std::max(1.0, std::abs(high)));
    value_axis->setRange(low - margin, high + margin);
    chart->legend()->setVisible(charts[i].size() > 1);
  }
}

}  // namespace egoreach::ui
