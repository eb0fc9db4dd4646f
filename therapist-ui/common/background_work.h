#pragma once
// Long work (backup, restore, check) off the window's thread: a worker runs it while a
// progress dialog shows how far it got and the window keeps repainting.

#include <functional>

#include <QString>

#include "egoreach/core/result.h"

class QWidget;

namespace egoreach::ui {

// `work` gets a progress callback (steps done, steps total) it may call from the worker.
using BackgroundWork = std::function<Status(const std::function<void(int, int)>&)>;

// Runs `work` behind a progress dialog labelled `label` over `parent` and gives its status.
Status run_in_background(QWidget* parent, const QString& label, const BackgroundWork& work);

}  // namespace egoreach::ui
