#pragma once
// The patient kiosk: the only thing on screen is the prescribed session (the active
// program's games) and a button to start it; nothing else of the dashboard exists in this
// mode, and the data layer refuses a kiosk everything but its own patient's session.

#include <memory>

#include <QWidget>

#include "common/dashboard_context.h"

class QLabel;
class QPushButton;

namespace egoreach::ui {

class GameProcess;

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

 private:
  const DashboardContext& context_;
  QStringList games_;
  int trials_ = 0;
  QLabel* status_ = nullptr;
  std::vector<QPushButton*> buttons_;
  GameProcess* game_ = nullptr;
};

}  // namespace egoreach::ui
