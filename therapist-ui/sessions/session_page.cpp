#include "sessions/session_page.h"

#include <cmath>

#include <QChart>
#include <QChartView>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineSeries>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <QValueAxis>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/sessions.h"
#include "sessions/trial_table_model.h"

namespace egoreach::ui {

namespace {

// Side view of a path: horizontal distance from its first point, and height (metres).
QList<QPointF> side_view(const std::vector<glm::dvec3>& path_m) {
  QList<QPointF> points;
  if (path_m.empty())
    return points;
  const glm::dvec3 start = path_m.front();
  for (const glm::dvec3& p : path_m)
    points << QPointF(std::hypot(p.x - start.x, p.z - start.z), p.y);
  return points;
}

std::vector<glm::dvec3> displayed_path(const std::optional<std::string>& details) {
  std::vector<glm::dvec3> path;
  if (!details)
    return path;
  const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(*details)).object();
  for (const QJsonValue& v : root.value(QStringLiteral("displayed_hand"))
                                 .toObject()
                                 .value(QStringLiteral("palm_world_m"))
                                 .toArray()) {
    const QJsonArray xyz = v.toArray();
    if (xyz.size() == 3)
      path.emplace_back(xyz[0].toDouble(), xyz[1].toDouble(), xyz[2].toDouble());
  }
  return path;
}

std::string playing_hand(const std::optional<std::string>& details) {
  if (!details)
    return "RightHand";
  const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(*details)).object();
  return root.value(QStringLiteral("handedness")).toString() == QStringLiteral("left")
             ? "LeftHand"
             : "RightHand";
}

std::vector<glm::dvec3> real_path(const db::MotionRecording& motion, const std::string& hand) {
  std::vector<glm::dvec3> path;
  const int joint = motion.skeleton.find(hand);
  if (joint < 0)
    return path;
  for (int f = 0; f < motion.frame_count(); ++f)
    path.emplace_back(
        glm::dvec3(motion.world_frame(f)[static_cast<std::size_t>(joint)].position_world_m));
  return path;
}

}  // namespace

SessionPage::SessionPage(const DashboardContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* layout = new QVBoxLayout(this);
  title_ = page_title();
  layout->addWidget(title_);
  auto* splitter = new QSplitter(Qt::Vertical);
  model_ = new TrialTableModel(this);
  table_ = new QTableView;
  table_->setObjectName(QStringLiteral("session_trials"));
  table_->setAccessibleName(tr("Trials of the session"));
  table_->setModel(model_);
  table_->setTabKeyNavigation(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  splitter->addWidget(table_);
  paths_ = new QChartView;
  paths_->setObjectName(QStringLiteral("trial_paths"));
  paths_->setAccessibleName(tr("Hand paths of the selected trial"));
  paths_->setFocusPolicy(Qt::StrongFocus);
  paths_->setRenderHint(QPainter::Antialiasing);
  paths_->setMinimumHeight(220);
  splitter->addWidget(paths_);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter, 1);
  problem_ = new QLabel;
  problem_->setWordWrap(true);
  layout->addWidget(problem_);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { show_trial(current.row()); });
}

void SessionPage::show_session(std::int64_t session_id) {
  session_id_ = session_id;
  problem_->clear();
  auto session = db::SessionRepository(*context_.database).get(context_.principal, session_id);
  auto trials =
      db::TrialRepository(*context_.database).list_for_session(context_.principal, session_id);
  if (!session || !trials) {
    problem_->setText(qs(!session ? session.error() : trials.error()));
    model_->set_trials({});
    return;
  }
  const db::Session& s = session.value();
  title_->setText(tr("Session of %1 — %2, %3")
                      .arg(date_text(s.started_at_ms), qs(s.game),
                           status_text(std::string(db::session_status_name(s.status)))));
  model_->set_trials(std::move(trials.value()));
  if (model_->rowCount() > 0)
    table_->selectRow(0);
  show_trial(model_->rowCount() > 0 ? 0 : -1);
}

int SessionPage::real_path_points() const {
  const auto series = paths_->chart()->series();
  return series.size() > 0 ? static_cast<int>(static_cast<QLineSeries*>(series[0])->count()) : 0;
}

int SessionPage::displayed_path_points() const {
  const auto series = paths_->chart()->series();
  return series.size() > 1 ? static_cast<int>(static_cast<QLineSeries*>(series[1])->count()) : 0;
}

void SessionPage::show_trial(int row) {
  QChart* chart = paths_->chart();
  chart->removeAllSeries();
  for (QAbstractAxis* axis : chart->axes())
    chart->removeAxis(axis);
  if (row < 0 || row >= model_->rowCount()) {
    chart->setTitle(tr("No trial selected"));
    return;
  }
  const db::Trial& trial = model_->trials()[static_cast<std::size_t>(row)];
  chart->setTitle(tr("Hand paths of trial %1 (side view)").arg(trial.record.trial_index + 1));
  std::vector<glm::dvec3> real;
  auto motion = db::TrialRepository(*context_.database).motion(context_.principal, trial.id);
  if (motion && motion.value()) {
    auto decoded = db::decode_motion_recording(motion.value()->bytes);
    if (decoded)
      real = real_path(decoded.value(), playing_hand(trial.record.details_json));
  }
  auto* real_series = new QLineSeries;
  real_series->setName(tr("Real hand"));
  real_series->append(side_view(real));
  auto* shown_series = new QLineSeries;
  shown_series->setName(tr("Displayed hand"));
  shown_series->append(side_view(displayed_path(trial.record.details_json)));
  chart->addSeries(real_series);
  chart->addSeries(shown_series);
  auto* x = new QValueAxis;
  x->setTitleText(tr("Horizontal distance from the start (m)"));
  auto* y = new QValueAxis;
  y->setTitleText(tr("Height (m)"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  double x_max = 0.1, y_min = INFINITY, y_max = -INFINITY;
  for (QLineSeries* series : {real_series, shown_series}) {
    series->attachAxis(x);
    series->attachAxis(y);
    for (const QPointF& p : series->points()) {
      x_max = std::max(x_max, p.x());
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
  }
  if (!std::isfinite(y_min)) {
    y_min = 0.0;
    y_max = 2.0;
  }
  x->setRange(0.0, x_max * 1.05);
  y->setRange(y_min - 0.05, y_max + 0.05);
}

}  // namespace egoreach::ui
