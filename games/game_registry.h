#pragma once
// The games of this build, by name: what egoreach-play --list-games prints and the
// dashboard lists, and the factory that creates one for a session.

#include <memory>
#include <span>
#include <string_view>

#include "egoreach/core/result.h"
#include "framework/game.h"

namespace egoreach::games {

struct GameInfo {
  std::string_view name;  // stable: stored with every session
  std::string_view description;
  std::span<const ParameterSpec> parameters;
};

std::span<const GameInfo> available_games();

// Errors: an unknown name (listing the known ones), bad parameters, a body the game cannot
// be played on.
Result<std::unique_ptr<Game>> make_game(std::string_view name, const GameSetup& setup);

}  // namespace egoreach::games
