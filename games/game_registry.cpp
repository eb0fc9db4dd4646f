#include "game_registry.h"

#include <array>
#include <string>

#include "calibration/calibration_game.h"
#include "reaching/reaching_game.h"
#include "self_touch/self_touch_game.h"

namespace egoreach::games {

std::span<const GameInfo> available_games() {
  static const std::array<GameInfo, 3> games = {{
      {CalibrationGame::kName, CalibrationGame::kDescription, CalibrationGame::parameters()},
      {ReachingGame::kName, ReachingGame::kDescription, ReachingGame::parameters()},
      {SelfTouchGame::kName, SelfTouchGame::kDescription, SelfTouchGame::parameters()},
  }};
  return games;
}

Result<std::unique_ptr<Game>> make_game(std::string_view name, const GameSetup& setup) {
  if (name == CalibrationGame::kName)
    return CalibrationGame::create(setup);
  if (name == ReachingGame::kName)
    return ReachingGame::create(setup);
  if (name == SelfTouchGame::kName)
    return SelfTouchGame::create(setup);
  std::string known;
  for (const GameInfo& info : available_games())
    known += (known.empty() ? "" : ", ") + std::string(info.name);
  return make_error("unknown game '" + std::string(name) + "' (games: " + known + ")");
}

}  // namespace egoreach::games
