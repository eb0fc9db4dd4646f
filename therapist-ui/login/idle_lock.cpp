#include "login/idle_lock.h"

#include <QCoreApplication>
#include <QEvent>

namespace egoreach::ui {

IdleLock::IdleLock(int timeout_ms, QObject* parent) : QObject(parent) {
  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, &IdleLock::idle);
  QCoreApplication::instance()->installEventFilter(this);
  set_timeout_ms(timeout_ms);
}

void IdleLock::set_timeout_ms(int timeout_ms) {
  timeout_ms_ = timeout_ms;
  restart();
}

void IdleLock::restart() {
  if (timeout_ms_ > 0)
    timer_.start(timeout_ms_);
  else
    timer_.stop();
}

bool IdleLock::eventFilter(QObject* watched, QEvent* event) {
  switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::MouseButtonPress:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::TouchBegin:
      restart();
      break;
    default:
      break;
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace egoreach::ui
