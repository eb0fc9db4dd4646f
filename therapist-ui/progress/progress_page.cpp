#include "progress/progress_page.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <QChart>
#include <QChartView>
#include <QDateTime>
#include <QDateTimeAxis>
#include <QGridLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QScatterSeries>
#include <QScrollArea>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/trials.h"
#include "questionnaires/clinic_catalogue.h"
#include "questionnaires/score_names.h"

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
  tabs_ = new QTabWidget;
  layout->addWidget(tabs_, 1);
  auto* sessions = new QWidget;
  auto* grid = new QGridLayout(sessions);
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
  tabs_->addTab(sessions, tr("Sessions"));
  auto* scores = new QWidget;
  auto* score_column = new QVBoxLayout(scores);
  score_grid_ = new QGridLayout;
  score_column->addLayout(score_grid_, 1);
  entry_ = new QLabel;
  entry_->setObjectName(QStringLiteral("score_entry"));
  entry_->setWordWrap(true);
  entry_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  score_column->addWidget(entry_);
  auto* scroll = new QScrollArea;
  scroll->setWidget(scores);
  scroll->setWidgetResizable(true);
  scroll->setFocusPolicy(Qt::NoFocus);
  tabs_->addTab(scroll, tr("Questionnaires and scales"));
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
  show_scores(patient_id);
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

namespace {

struct ScoreSeries {
  std::string score;  // the definition's score id
  QString name;
  QList<QPointF> points;  // (time ms, score)
};

void add_point(std::vector<ScoreSeries>& series, const std::string& score, const QString& name,
               double at_ms, double value) {
  auto found = std::find_if(series.begin(), series.end(),
                            [&](const ScoreSeries& s) { return s.name == name; });
  if (found == series.end()) {
    series.push_back({score, name, {}});
    found = series.end() - 1;
  }
  found->points << QPointF(at_ms, value);
}

QString number_text(double value) {
  return QLocale().toString(value, 'g', 4);
}

// "Title, date" then one line per item ("text: answer", "credited" for a credited item)
// and the scores.
QString entry_details(const instruments::Instrument& in, const std::string& language,
                      std::int64_t at_ms, const QString& side,
                      const instruments::ScoredAnswers& scored) {
  QString text = qs(in.text(language, "title")) + QStringLiteral(", ") + date_text(at_ms);
  if (!side.isEmpty())
    text += QStringLiteral(", ") + side;
  for (const instruments::Item& item : in.items) {
    const auto answer = scored.answers.find(item.id);
    if (answer == scored.answers.end())
      continue;
    const bool credited =
        std::find(scored.credited.begin(), scored.credited.end(), item.id) != scored.credited.end();
    text += QStringLiteral("\n") + qs(in.text(language, item.id)) + QStringLiteral(": ") +
            QString::number(answer->second) +
            (credited ? QStringLiteral(" (") + ProgressPage::tr("credited") + QStringLiteral(")")
                      : QString());
  }
  for (const instruments::NamedScore& s : scored.scores)
    text += QStringLiteral("\n") + score_name(s.id) + QStringLiteral(": ") + number_text(s.value);
  return text;
}

}  // namespace

void ProgressPage::show_scores(std::int64_t patient_id) {
  for (auto& [id, view] : score_views_)
    delete view;
  score_views_.clear();
  entries_.clear();
  entry_->clear();
  const db::Database& database = *context_.database;
  const db::Principal& who = context_.principal;
  auto catalogue = clinic_catalogue(context_);
  auto responses = db::QuestionnaireRepository(database).list_for_patient(who, patient_id);
  auto assessments = db::AssessmentRepository(database).list_for_patient(who, patient_id);
  if (!catalogue || !responses || !assessments) {
    entry_->setText(qs(!catalogue   ? catalogue.error()
                       : !responses ? responses.error()
                                    : assessments.error()));
    return;
  }
  const std::string language = instrument_language().toStdString();
  std::map<std::string, std::vector<ScoreSeries>> charts;
  for (const db::QuestionnaireResponse& r : responses.value()) {
    const instruments::Instrument* in = catalogue.value().find(r.data.instrument);
    if (in == nullptr || r.data.scores.empty())
      continue;
    const double t = static_cast<double>(r.answered_at_ms);
    for (const instruments::ScoreRule& rule : in->scores) {
      const auto score = r.data.scores.find(rule.id);
      if (score != r.data.scores.end())
        add_point(charts[in->id], rule.id, score_name(rule.id), t, score->second);
    }
    auto scored = instruments::score_available(*in, r.data.answers);
    instruments::ScoredAnswers shown =
        scored ? std::move(scored).value() : instruments::ScoredAnswers{};
    shown.scores.clear();
    for (const auto& [id, value] : r.data.scores)
      shown.scores.push_back({id, value});
    entries_.push_back({in->id, t, entry_details(*in, language, r.answered_at_ms, {}, shown)});
  }
  // A scale's sections come from its stored items; a row stored without them shows its
  // score alone.
  std::map<std::string, std::set<std::string>> sides;
  for (const db::Assessment& a : assessments.value())
    sides[a.data.instrument].insert(a.data.side);
  for (const db::Assessment& a : assessments.value()) {
    const instruments::Instrument* in = catalogue.value().find(a.data.instrument);
    if (in == nullptr)
      continue;
    const double t = static_cast<double>(a.assessed_at_ms);
    const std::string stored_score = db::assessment_score_id(*in, a.data.side);
    const bool per_hand = stored_score != "total";
    const QString suffix = !per_hand && sides[in->id].size() > 1
                               ? QStringLiteral(" (") + side_text(a.data.side) + QStringLiteral(")")
                               : QString();
    auto items = db::parse_assessment_items(a.data.items);
    auto scored = items && !items.value().empty()
                      ? instruments::score_available(*in, items.value())
                      : Result<instruments::ScoredAnswers>(instruments::ScoredAnswers{});
    instruments::ScoredAnswers shown =
        scored ? std::move(scored).value() : instruments::ScoredAnswers{};
    if (shown.scores.empty())
      shown.scores.push_back({stored_score, a.data.score});
    std::vector<instruments::NamedScore> counted;
    for (const instruments::NamedScore& s : shown.scores) {
      if (per_hand && s.id != stored_score)
        continue;
      // The stored score is the one the data layer checked; the sections follow the items.
      const double value = s.id == stored_score ? a.data.score : s.value;
      add_point(charts[in->id], s.id, score_name(s.id) + suffix, t, value);
      counted.push_back({s.id, value});
    }
    shown.scores = counted;
    entries_.push_back(
        {in->id, t, entry_details(*in, language, a.assessed_at_ms, side_text(a.data.side), shown)});
  }

  int index = 0;
  for (auto& [id, series] : charts) {
    const instruments::Instrument* in = catalogue.value().find(id);
    auto* view = new QChartView;
    const QString title = qs(in->text(language, "title"));
    view->setObjectName(QStringLiteral("score_chart_") + qs(id));
    view->setAccessibleName(title);
    view->setFocusPolicy(Qt::StrongFocus);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(360, 240);
    QChart* chart = view->chart();
    chart->setTitle(title);
    double first = INFINITY;
    double last = -INFINITY;
    for (const ScoreSeries& s : series) {
      for (const QPointF& p : s.points) {
        first = std::min(first, p.x());
        last = std::max(last, p.x());
      }
    }
    if (last - first < 86'400'000.0)
      last = first + 86'400'000.0;
    const double pad = 0.04 * (last - first);
    auto* time_axis = new QDateTimeAxis;
    time_axis->setFormat(QStringLiteral("dd.MM"));
    time_axis->setRange(QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(first - pad)),
                        QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(last + pad)));
    // The instrument's range: the scores of one chart share it (a scale's sections are
    // parts of its total, so the axis spans the total's).
    const auto ranges = instruments::score_ranges(*in);
    double low = INFINITY;
    double high = -INFINITY;
    for (const ScoreSeries& s : series) {
      const auto range = ranges.find(s.score);
      if (range != ranges.end()) {
        low = std::min(low, range->second.first);
        high = std::max(high, range->second.second);
      }
    }
    if (!std::isfinite(low) || high <= low) {
      low = 0.0;
      high = 1.0;
    }
    auto* value_axis = new QValueAxis;
    value_axis->setRange(low, high);
    chart->addAxis(time_axis, Qt::AlignBottom);
    chart->addAxis(value_axis, Qt::AlignLeft);
    for (const ScoreSeries& s : series) {
      auto* line = new QLineSeries;
      line->setName(s.name);
      line->append(s.points);
      auto* dots = new QScatterSeries;
      dots->setName(s.name);
      dots->setMarkerSize(7.0);
      dots->append(s.points);
      chart->addSeries(line);
      chart->addSeries(dots);
      for (QAbstractSeries* x :
           {static_cast<QAbstractSeries*>(line), static_cast<QAbstractSeries*>(dots)}) {
        x->attachAxis(time_axis);
        x->attachAxis(value_axis);
      }
      chart->legend()->markers(dots).front()->setVisible(false);
      connect(dots, &QScatterSeries::clicked, this,
              [this, instrument = id](const QPointF& p) { open_entry_near(instrument, p.x()); });
    }
    score_grid_->addWidget(view, index / 2, index % 2);
    score_views_[id] = view;
    ++index;
  }
  if (score_views_.empty())
    entry_->setText(tr("No questionnaire or clinical scale is recorded yet."));
}

bool ProgressPage::open_entry_near(const std::string& instrument, double at_ms) {
  const ScoreEntry* best = nullptr;
  for (const ScoreEntry& e : entries_) {
    if (e.instrument == instrument &&
        (best == nullptr || std::abs(e.at_ms - at_ms) < std::abs(best->at_ms - at_ms)))
      best = &e;
  }
  if (best == nullptr)
    return false;
  entry_->setText(best->details);
  return true;
}

QString ProgressPage::entry_text() const {
  return entry_->text();
}

}  // namespace egoreach::ui
