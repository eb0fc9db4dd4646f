#pragma once
// What every screen works with: the open clinical database and the signed-in user. Every
// repository call passes that principal, so the data layer refuses what the role does not
// allow even when a screen forgets to hide a control.

#include <QString>

#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::ui {

struct DashboardContext {
  const db::Database* database = nullptr;
  db::Principal principal;
  QString play_executable;  // egoreach-play: every game runs as its own process
};

}  // namespace egoreach::ui
