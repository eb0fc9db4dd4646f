#include "sessions/session_monitor.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/game_process.h"
#include "egoreach/db/program_gain.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "sessions/progress_event.h"
#include "sessions/trial_table_model.h"

namespace egoreach::ui {

namespace {

// The game whose procedure sets each trial's level itself (no session gain to decide).
bool is_procedure(const QString& game) {
  return game == QStringLiteral("calibration");
}

}  // namespace

void add_mode_choices(QComboBox* box) {
  box->addItem(SessionMonitor::tr("Headset (the system's OpenXR runtime)"), kModeXr);
  box->addItem(SessionMonitor::tr("Desktop window"), kModeDesktop);
  box->addItem(SessionMonitor::tr("Simulated patient (demonstration)"), kModeHeadless);
}

SessionMonitor::SessionMonitor(const DashboardContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QHBoxLayout;
  title_ = new QLabel(tr("No session running."));
  title_->setObjectName(QStringLiteral("monitor_title"));
  bar->addWidget(title_, 1);
  stop_ = new QPushButton(tr("S&top the session"));
  stop_->setObjectName(QStringLiteral("stop_session"));
  stop_->setEnabled(false);
  bar->addWidget(stop_);
  layout->addLayout(bar);
  counts_ = new QLabel;
  counts_->setObjectName(QStringLiteral("monitor_counts"));
  gain_ = new QLabel;
  gain_->setObjectName(QStringLiteral("monitor_gain"));
  gain_->setWordWrap(true);
  target_ = new QLabel;
  target_->setObjectName(QStringLiteral("monitor_target"));
  status_ = new QLabel;
  status_->setObjectName(QStringLiteral("monitor_status"));
  status_->setWordWrap(true);
  for (QLabel* label : {counts_, gain_, target_, status_}) {
    label->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    layout->addWidget(label);
  }
  trials_ = new TrialTableModel(this);
  table_ = new QTableView;
  table_->setObjectName(QStringLiteral("monitor_trials"));
  table_->setAccessibleName(tr("Trials of the running session"));
  table_->setModel(trials_);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  layout->addWidget(table_, 1);

  game_ = new GameProcess(context_.play_executable, this);
  connect(stop_, &QPushButton::clicked, this, &SessionMonitor::stop);
  connect(game_, &GameProcess::output_line, this, &SessionMonitor::on_line);
  connect(game_, &GameProcess::ended, this, &SessionMonitor::on_ended);
}

SessionMonitor::~SessionMonitor() = default;

bool SessionMonitor::start(std::int64_t patient_id, const QString& game, const QString& mode,
                           int trials) {
  if (running())
    return false;
  const db::Database& database = *context_.database;
  auto request = db::next_session_request(database, context_.principal, patient_id,
                                          game.toStdString(), is_procedure(game),
                                          trials > 0 ? std::optional<int>(trials) : std::nullopt);
  Result<std::int64_t> planned =
      request ? db::SessionRepository(database).plan(context_.principal, request.value())
              : Result<std::int64_t>(Error{request.error()});
  trials_->set_trials({});
  target_->clear();
  if (!planned) {
    session_id_ = 0;
    counts_->clear();
    gain_->clear();
    status_->setText(tr("The session could not be planned: %1").arg(qs(planned.error())));
    return false;
  }
  session_id_ = planned.value();
  planned_ = request.value().trials;
  stop_requested_ = false;
  title_->setText(tr("Session %1: %2").arg(session_id_).arg(game));
  gain_->setText(tr("Gain in force: %1 (%2)")
                     .arg(is_procedure(game) ? tr("set by the procedure, trial by trial")
                                             : ui::gain_text(request.value().gain_db),
                          qs(request.value().gain_reason)));
  status_->setText(tr("Starting the game…"));
  show_counts();
  stop_->setEnabled(true);
  GameLaunch launch;
  launch.game = game;
  launch.database = database.location();
  launch.patient_id = patient_id;
  launch.mode = mode;
  launch.session_id = session_id_;
  game_->start(launch);
  return true;
}

bool SessionMonitor::running() const {
  return game_->running();
}

void SessionMonitor::stop() {
  if (!running())
    return;
  stop_requested_ = true;
  stop_->setEnabled(false);
  status_->setText(tr("Stopping: the trial under way is dropped, the committed ones kept…"));
  game_->stop();
}

qint64 SessionMonitor::game_process_id() const {
  return running() ? game_->process_id() : 0;
}

QString SessionMonitor::counts_text() const {
  return counts_->text();
}

QString SessionMonitor::gain_text() const {
  return gain_->text();
}

QString SessionMonitor::target_text() const {
  return target_->text();
}

QString SessionMonitor::status_text() const {
  return status_->text();
}

void SessionMonitor::on_line(const QString& line) {
  emit output_line(line);
  const std::optional<ProgressEvent> event = parse_progress_line(line);
  if (event && event->session_id == session_id_)
    on_event(*event);
}

void SessionMonitor::on_event(const ProgressEvent& event) {
  switch (event.kind) {
    case ProgressEvent::Kind::kSession:
      planned_ = event.trials;
      status_->setText(tr("Running."));
      show_counts();
      break;
    case ProgressEvent::Kind::kTarget:
      target_->setText(
          tr("Current target: %1, trial %2").arg(event.target).arg(event.trial.trial_index + 1));
      break;
    case ProgressEvent::Kind::kTrial: {
      db::Trial trial;
      trial.record = event.trial;
      trials_->append(trial);
      gain_->setText(tr("Gain in force: %1").arg(ui::gain_text(event.trial.gain_db)));
      show_counts();
      emit trial_shown(event.trial.trial_index + 1);
      break;
    }
    case ProgressEvent::Kind::kEnd:
      break;
  }
}

void SessionMonitor::show_counts() {
  const std::vector<db::Trial>& done = trials_->trials();
  int successes = 0;
  for (const db::Trial& t : done)
    successes += t.record.success ? 1 : 0;
  const int n = static_cast<int>(done.size());
  counts_->setText(
      tr("Trials done: %1 of %2; success: %3")
          .arg(n)
          .arg(planned_)
          .arg(n == 0 ? tr("none yet")
                      : QLocale().toString(100.0 * successes / n, 'f', 0) + QStringLiteral(" %")));
}

void SessionMonitor::on_ended(bool ok, const QString& problem) {
  stop_->setEnabled(false);
  QString text = problem;
  if (!ok) {
    // A game that died leaves its session active: mark it interrupted now (its committed
    // trials stay), rather than at the next opening of the database.
    if (auto marked = db::mark_interrupted_sessions(*context_.database); !marked)
      text += QLatin1Char('\n') + qs(marked.error());
  }
  db::SessionRepository sessions(*context_.database);
  auto session = sessions.get(context_.principal, session_id_);
  // A game that ended before claiming its session (no headset runtime, no display) leaves
  // it planned: nobody will play it, so staff cancel it rather than leave it pending.
  if (session && session.value().status == db::SessionStatus::kPlanned &&
      context_.principal.is_staff()) {
    if (Status cancelled = sessions.cancel(context_.principal, session_id_); !cancelled)
      text += QLatin1Char('\n') + qs(cancelled.error());
    session = sessions.get(context_.principal, session_id_);
  }
  reload_from_database();
  const QString status =
      session ? ui::status_text(std::string(db::session_status_name(session.value().status)))
              : qs(session.error());
  status_->setText(text.isEmpty() ? tr("Session %1.").arg(status)
                                  : tr("Session %1. %2").arg(status, text));
  emit finished(ok);
}

void SessionMonitor::reload_from_database() {
  // What was stored is the record: the lines of a game that died may have missed a commit.
  auto stored =
      db::TrialRepository(*context_.database).list_for_session(context_.principal, session_id_);
  if (!stored)
    return;
  trials_->set_trials(std::move(stored).value());
  show_counts();
}

}  // namespace egoreach::ui
