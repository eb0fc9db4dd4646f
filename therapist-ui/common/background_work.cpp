#include "common/background_work.h"

#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrentRun>

namespace egoreach::ui {

Status run_in_background(QWidget* parent, const QString& label, const BackgroundWork& work) {
  QProgressDialog progress(label, QString(), 0, 100, parent);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  progress.setValue(0);
  QFutureWatcher<QString> watcher;
  // Progress crosses from the worker to the window through queued calls.
  QObject::connect(&watcher, &QFutureWatcher<QString>::progressValueChanged, &progress,
                   &QProgressDialog::setValue);
  QEventLoop loop;
  QObject::connect(&watcher, &QFutureWatcher<QString>::finished, &loop, &QEventLoop::quit);
  watcher.setFuture(QtConcurrent::run([work](QPromise<QString>& promise) {
    promise.setProgressRange(0, 100);
    Status s = work([&](int done, int total) {
      if (total > 0)
        promise.setProgressValue(100 * done / total);
    });
    // (error text, empty when done): a future's value must be default-constructible.
    promise.addResult(s ? QString() : QString::fromStdString(s.error()));
  }));
  loop.exec();
  const QString error = watcher.result();
  if (!error.isEmpty())
    return make_error(error.toStdString());
  return {};
}

}  // namespace egoreach::ui
