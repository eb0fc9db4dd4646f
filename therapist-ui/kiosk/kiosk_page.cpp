#include "kiosk/kiosk_page.h"

#include <QLabel>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/game_process.h"
#include "common/labels.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/program_gain.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "kiosk/due_questionnaires.h"
#include "kiosk/kiosk_questionnaire.h"
#include "questionnaires/clinic_catalogue.h"

namespace egoreach::ui {

KioskPage::KioskPage(const DashboardContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* outer = new QVBoxLayout(this);
  stack_ = new QStackedWidget;
  outer->addWidget(stack_);
  home_ = new QWidget;
  stack_->addWidget(home_);
  auto* layout = new QVBoxLayout(home_);
  layout->addStretch();
  auto* title = page_title(1.8);
  const QFont big = title->font();
  title->setAlignment(Qt::AlignCenter);
  layout->addWidget(title);
  status_ = new QLabel;
  status_->setAlignment(Qt::AlignCenter);
  status_->setWordWrap(true);
  layout->addWidget(status_);

  const db::Principal& who = context_.principal;
  const std::int64_t patient = who.patient_id.value_or(0);
  auto program = db::ProgramRepository(*context_.database).active_for_patient(who, patient);
  title->setText(tr("Hello! Today's exercises"));
  if (program && program.value()) {
    trials_ = program.value()->data.trials_per_session;
    for (const std::string& g : program.value()->data.games)
      games_ << qs(g);
  }
  if (games_.isEmpty())
    status_->setText(tr("Nothing is prescribed for today. Please ask your therapist."));
  for (const QString& game : games_) {
    auto* button = new QPushButton(tr("Start: %1").arg(game));
    button->setMinimumHeight(64);
    button->setFont(big);
    layout->addWidget(button, 0, Qt::AlignHCenter);
    buttons_.push_back(button);
    connect(button, &QPushButton::clicked, this, [this, game] { start(game); });
  }
  layout->addStretch();
  game_ = new GameProcess(context_.play_executable, this);
  connect(game_, &GameProcess::ended, this, [this](bool ok, const QString& problem) {
    // A game that died leaves its session active: mark it interrupted now (its committed
    // trials stay), rather than at the next opening of the database.
    QString text = ok ? tr("Well done, the session is over.") : problem;
    if (!ok) {
      if (auto marked = db::mark_interrupted_sessions(*context_.database); !marked)
        text += QLatin1Char('\n') + qs(marked.error());
    }
    status_->setText(text);
    for (QPushButton* b : buttons_)
      b->setEnabled(true);
    if (ok)
      ask_due_questionnaire();
  });
  ask_due_questionnaire();
}

void KioskPage::ask_due_questionnaire() {
  const std::int64_t patient = context_.principal.patient_id.value_or(0);
  auto due = due_questionnaires(*context_.database, context_.principal, patient);
  if (!due || due.value().empty()) {
    if (!due)
      status_->setText(qs(due.error()));
    return;
  }
  auto catalogue = clinic_catalogue(context_);
  const instruments::Instrument* in =
      catalogue ? catalogue.value().find(due.value().front().instrument) : nullptr;
  if (in == nullptr) {
    status_->setText(catalogue ? tr("The questionnaire is not available.") : qs(catalogue.error()));
    return;
  }
  delete questionnaire_;
  questionnaire_ = new KioskQuestionnaire(*in, instrument_language());
  questionnaire_session_ = due.value().front().session_id;
  stack_->addWidget(questionnaire_);
  stack_->setCurrentWidget(questionnaire_);
  connect(questionnaire_, &KioskQuestionnaire::confirmed, this, &KioskPage::stored);
}

void KioskPage::stored(const instruments::Answers& answers) {
  db::QuestionnaireResponseData r;
  r.patient_id = context_.principal.patient_id.value_or(0);
  r.session_id = questionnaire_session_;
  r.instrument = questionnaire_->instrument().id;
  r.instrument_version = questionnaire_->instrument().version;
  r.answers = answers;
  auto created = db::QuestionnaireRepository(*context_.database).create(context_.principal, r);
  if (!created) {
    questionnaire_->show_problem(qs(created.error()));  // the answers stay on screen
    return;
  }
  stack_->setCurrentWidget(home_);
  questionnaire_->deleteLater();
  questionnaire_ = nullptr;
  status_->setText(tr("Thank you, your answers are saved."));
  ask_due_questionnaire();
}

KioskPage::~KioskPage() = default;

bool KioskPage::start(const QString& game) {
  if (!games_.contains(game) || game_->running())
    return false;
  for (QPushButton* b : buttons_)
    b->setEnabled(false);
  // The session is planned as the kiosk account's, then played by the game (--session).
  const std::int64_t patient = context_.principal.patient_id.value_or(0);
  auto request = db::next_session_request(*context_.database, context_.principal, patient,
                                          game.toStdString(), false, trials_);
  auto planned =
      request ? db::SessionRepository(*context_.database).plan(context_.principal, request.value())
              : Result<std::int64_t>(Error{request.error()});
  if (!planned) {
    status_->setText(qs(planned.error()));
    for (QPushButton* b : buttons_)
      b->setEnabled(true);
    return false;
  }
  status_->setText(tr("The session is running…"));
  GameLaunch launch;
  launch.game = game;
  launch.database = context_.database->location();
  launch.patient_id = patient;
  launch.session_id = planned.value();
  game_->start(launch);
  return true;
}

qint64 KioskPage::game_process_id() const {
  return game_->running() ? game_->process_id() : 0;
}

QString KioskPage::status_text() const {
  return status_->text();
}

}  // namespace egoreach::ui
