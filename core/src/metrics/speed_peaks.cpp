#include "egoreach/core/metrics/speed_peaks.h"

#include <algorithm>
#include <cassert>

namespace egoreach::metrics {

std::vector<std::size_t> find_speed_peaks(std::span<const double> speed_m_per_s, std::size_t first,
                                          std::size_t last, const SpeedPeakRule& rule) {
  assert(first <= last && last < speed_m_per_s.size());
  const auto s = speed_m_per_s;
  const double peak = *std::max_element(s.begin() + static_cast<long>(first),
                                        s.begin() + static_cast<long>(last) + 1);
  std::vector<std::size_t> peaks;
  if (!(peak > 0.0))
    return peaks;
  const double min_height = rule.min_peak_fraction * peak;
  const double min_dip = rule.min_prominence_fraction * peak;
  // Lowest speed since the last kept peak, to measure the dip before the next maximum.
  double valley = s[first];
  for (std::size_t i = first; i <= last; ++i) {
    // A window edge counts as a maximum when the speed falls away from it.
    const bool rises = i == first || s[i] > s[i - 1];
    const bool falls_or_flat = i == last || s[i] >= s[i + 1];
    valley = std::min(valley, s[i]);
    if (!(rises && falls_or_flat) || s[i] < min_height)
      continue;
    if (peaks.empty()) {
      peaks.push_back(i);
    } else if (std::min(s[peaks.back()], s[i]) - valley >= min_dip) {
      peaks.push_back(i);
    } else if (s[i] > s[peaks.back()]) {
      peaks.back() = i;  // same bell: keep its highest sample
    } else {
      continue;
    }
    valley = s[i];
  }
  return peaks;
}

}  // namespace egoreach::metrics
