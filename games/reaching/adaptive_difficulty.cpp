#include "reaching/adaptive_difficulty.h"

#include <algorithm>
#include <cmath>

namespace egoreach::games {

Status validate(const DifficultyRule& r) {
  if (!std::isfinite(r.start) || !std::isfinite(r.min) || !std::isfinite(r.max) ||
      !std::isfinite(r.step) || !std::isfinite(r.target_success_rate))
    return make_error("difficulty: every value must be finite");
  if (r.min > r.max)
    return make_error("difficulty: min must not exceed max");
  if (r.start < r.min || r.start > r.max)
    return make_error("difficulty: start must lie in [min, max]");
  if (!(r.step > 0.0))
    return make_error("difficulty: step must be positive");
  if (!(r.target_success_rate > 0.0 && r.target_success_rate < 1.0))
    return make_error("difficulty: target_success_rate must be in (0, 1)");
  return {};
}

void AdaptiveDifficulty::record(bool success) {
  const double p = rule_.target_success_rate;
  const double change = success ? rule_.step * (1.0 - p) : -rule_.step * p;
  level_ = std::clamp(level_ + change, rule_.min, rule_.max);
}

}  // namespace egoreach::games
