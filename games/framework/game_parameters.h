#pragma once
// A game's prescribed parameters (the therapist's settings of one game in a program): named
// numbers, each declared by the game with a default, a range and a one-line meaning, so a
// prescription is checked before a session starts and a dashboard can list them.

#include <map>
#include <span>
#include <string>
#include <string_view>

#include "egoreach/core/result.h"

namespace egoreach::games {

struct ParameterSpec {
  std::string_view name;
  double default_value = 0.0;
  double min_value = 0.0;
  double max_value = 0.0;
  std::string_view meaning;  // with its unit
};

using GameParameters = std::map<std::string, double, std::less<>>;

// The values of `specs` from `given` (defaults for the missing ones). Errors name the game
// and the parameter: an unknown name, a value outside its range or not finite.
Result<GameParameters> resolve_parameters(std::string_view game,
                                          std::span<const ParameterSpec> specs,
                                          const GameParameters& given);

}  // namespace egoreach::games
