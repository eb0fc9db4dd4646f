#include "framework/game_parameters.h"

#include <cmath>
#include <sstream>

namespace egoreach::games {

Result<GameParameters> resolve_parameters(std::string_view game,
                                          std::span<const ParameterSpec> specs,
                                          const GameParameters& given) {
  for (const auto& [name, value] : given) {
    bool known = false;
    for (const ParameterSpec& spec : specs)
      known = known || spec.name == name;
    if (!known)
      return make_error(std::string(game) + ": unknown parameter '" + name + "'");
  }
  GameParameters out;
  for (const ParameterSpec& spec : specs) {
    const auto it = given.find(spec.name);
    const double value = it == given.end() ? spec.default_value : it->second;
    if (!std::isfinite(value) || value < spec.min_value || value > spec.max_value) {
      std::ostringstream message;
      message << game << ": parameter '" << spec.name << "' is " << value << ", outside ["
              << spec.min_value << ", " << spec.max_value << "] (" << spec.meaning << ")";
      return make_error(message.str());
    }
    out.emplace(std::string(spec.name), value);
  }
  return out;
}

}  // namespace egoreach::games
