#include "egoreach/core/metrics/movement_rule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <vector>

namespace egoreach::metrics {
namespace {

struct Stretch {
  std::size_t first = 0;
  std::size_t last = 0;
};

}  // namespace

std::string describe(const MovementRule& rule) {
  char text[512];
  std::snprintf(text, sizeof text,
                "speed of the filtered positions >= %g%% of peak speed for at least %g s: onset = "
                "first sample of the first such stretch, offset = last sample of the last one; a "
                "stretch at a window edge whose fastest sample is that edge (a movement outside "
                "the window) is left out when another stretch exists",
                rule.speed_threshold_fraction * 100.0, rule.min_duration_s);
  return text;
}

Result<MovementWindow> find_movement(std::span<const double> speed_m_per_s, double interval_s,
                                     const MovementRule& rule) {
  if (!(rule.speed_threshold_fraction >= 0.0 && rule.speed_threshold_fraction < 1.0))
    return make_error("movement rule: speed_threshold_fraction must be in [0, 1)");
  if (!(rule.min_duration_s >= 0.0) || !std::isfinite(rule.min_duration_s))
    return make_error("movement rule: min_duration_s must be a finite duration >= 0 s");
  if (!(interval_s > 0.0))
    return make_error("movement rule: the sample interval must be positive");
  const auto s = speed_m_per_s;
  if (s.empty())
    return make_error("no samples to find a movement in");
  // Below a nanometre per second the speed is rounding in the filter, not motion.
  constexpr double kStill_m_per_s = 1e-9;
  const double peak = *std::max_element(s.begin(), s.end());
  if (!(peak > kStill_m_per_s))
    return make_error("no movement: the speed is zero throughout");
  const double threshold = rule.speed_threshold_fraction * peak;

  std::vector<Stretch> sustained;
  double longest_s = 0.0;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] < threshold) {
      ++i;
      continue;
    }
    Stretch stretch{i, i};
    while (stretch.last + 1 < s.size() && s[stretch.last + 1] >= threshold)
      ++stretch.last;
    const double duration_s = static_cast<double>(stretch.last - stretch.first) * interval_s;
    longest_s = std::max(longest_s, duration_s);
    // The small tolerance keeps a stretch of exactly min_duration_s on any sample grid.
    if (duration_s >= rule.min_duration_s * (1.0 - 1e-9))
      sustained.push_back(stretch);
    i = stretch.last + 1;
  }
  if (sustained.empty()) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "no sustained movement: the speed stays above %g%% of its peak for at most %g s, "
                  "less than %g s",
                  rule.speed_threshold_fraction * 100.0, longest_s, rule.min_duration_s);
    return make_error(text);
  }
  // A tail: the stretch touches an edge and is fastest there (a tie included, so that the
  // rule reads the same in both directions of time).
  const auto is_tail = [&](const Stretch& st) {
    const double top = *std::max_element(s.begin() + static_cast<long>(st.first),
                                         s.begin() + static_cast<long>(st.last) + 1);
    return (st.first == 0 && s.front() >= top) || (st.last + 1 == s.size() && s.back() >= top);
  };
  std::vector<Stretch> kept;
  std::copy_if(sustained.begin(), sustained.end(), std::back_inserter(kept),
               [&](const Stretch& st) { return !is_tail(st); });
  if (kept.empty())
    kept = sustained;

  MovementWindow window;
  window.onset = kept.front().first;
  window.offset = kept.back().last;
  window.peak =
      static_cast<std::size_t>(std::max_element(s.begin() + static_cast<long>(window.onset),
                                                s.begin() + static_cast<long>(window.offset) + 1) -
                               s.begin());
  return window;
}

}  // namespace egoreach::metrics
