#pragma once
// The patient kiosk: the only thing on screen is the prescribed session (the active
// program's games) and a button to start it, then the questionnaires due after it
// (due_questionnaires.h), one item per screen; nothing else of the dashboard exists in
// this mode, and the data layer refuses a kiosk everything but its own patient's session
// and answers.

#include <memory>

#include <QWidget>

#include "common/dashboard_context.h"
#include "egoreach/core/instruments/scoring.h"

class QLabel;
class QPushButton;
class QStackedWidget;

namespace egoreach::ui {

class GameProcess;
class KioskQuestionnaire;

class KioskPage : public QWidget {
  Q_OBJECT

 public:
  explicit KioskPage(const DashboardContext& context, QWidget* parent = nullptr);
  ~KioskPage() override;

  // The games of the active program (empty when nothing is prescribed).
  const QStringList& prescribed_games() const { return games_; }
  bool start(const QString& game);
  QString status_text() const;
  // The running game's process id, 0 when none runs.
  qint64 game_process_id() const;
  // The questionnaire on screen, null when none is due.
  KioskQuestionnaire* questionnaire() const { return questionnaire_; }
  // Asks the first questionnaire due, if any (after a session, and when the kiosk opens).
  void ask_due_questionnaire();

 private:
  void stored(const instruments::Answers& answers);

  const DashboardContext& context_;
  QStackedWidget* stack_ = nullptr;
  QWidget* home_ = nullptr;
  KioskQuestionnaire* questionnaire_ = nullptr;
  std::int64_t questionnaire_session_ = 0;
  QStringList games_;
  int trials_ = 0;
  QLabel* status_ = nullptr;
  std::vector<QPushButton*> buttons_;
  GameProcess* game_ = nullptr;
};

}  // namespace egoreach::ui
