#include "egoreach/core/metrics/movement_rule.h"

#include <algorithm>
#include <cstdio>

namespace egoreach::metrics {

std::string describe(const MovementRule& rule) {
  char text[128];
  std::snprintf(text, sizeof text,
                "speed >= %g%% of peak speed: onset = start of the rise to the peak, offset = last "
                "such sample",
                rule.speed_threshold_fraction * 100.0);
  return text;
}

Result<MovementWindow> find_movement(std::span<const double> speed_m_per_s,
                                     const MovementRule& rule) {
  if (!(rule.speed_threshold_fraction >= 0.0 && rule.speed_threshold_fraction < 1.0))
    return make_error("movement rule: speed_threshold_fraction must be in [0, 1)");
  if (speed_m_per_s.empty())
    return make_error("no samples to find a movement in");
  MovementWindow window;
  window.peak = static_cast<std::size_t>(
      std::max_element(speed_m_per_s.begin(), speed_m_per_s.end()) - speed_m_per_s.begin());
  const double peak = speed_m_per_s[window.peak];
  if (!(peak > 0.0))
    return make_error("no movement: the speed is zero throughout");
  const double threshold = rule.speed_threshold_fraction * peak;
  window.onset = window.peak;
  while (window.onset > 0 && speed_m_per_s[window.onset - 1] >= threshold)
    --window.onset;
  window.offset = window.peak;
  for (std::size_t i = speed_m_per_s.size(); i-- > window.peak;) {
    if (speed_m_per_s[i] >= threshold) {
      window.offset = i;
      break;
    }
  }
  return window;
}

}  // namespace egoreach::metrics
