#pragma once
// Locks a shared clinical workstation after a period without keyboard or mouse input.

#include <QObject>
#include <QTimer>

namespace egoreach::ui {

class IdleLock : public QObject {
  Q_OBJECT

 public:
  // Watches every input event of the application; timeout_ms <= 0 never locks.
  explicit IdleLock(int timeout_ms, QObject* parent = nullptr);

  void set_timeout_ms(int timeout_ms);
  int timeout_ms() const { return timeout_ms_; }

 signals:
  void idle();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void restart();

  int timeout_ms_ = 0;
  QTimer timer_;
};

}  // namespace egoreach::ui
