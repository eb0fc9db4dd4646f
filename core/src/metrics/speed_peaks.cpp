#include "egoreach/core/metrics/speed_peaks.h"

#include <algorithm>
#include <cassert>
#include <cstdio>

namespace egoreach::metrics {

std::string describe(const SpeedPeakRule& rule) {
  char text[128];
  std::snprintf(text, sizeof text, "local speed maxima with a prominence >= %g%% of peak speed",
                rule.min_prominence_fraction * 100.0);
  return text;
}

std::vector<std::size_t> find_speed_peaks(std::span<const double> speed_m_per_s, std::size_t first,
                                          std::size_t last, const SpeedPeakRule& rule) {
  assert(first <= last && last < speed_m_per_s.size());
  const auto s = speed_m_per_s;
  const double peak = *std::max_element(s.begin() + static_cast<long>(first),
                                        s.begin() + static_cast<long>(last) + 1);
  std::vector<std::size_t> peaks;
  if (!(peak > 0.0))
    return peaks;
  const double min_prominence = rule.min_prominence_fraction * peak;
  for (std::size_t i = first; i <= last;) {
    // The plateau [i, j] of equal speeds.
    std::size_t j = i;
    while (j < last && s[j + 1] == s[i])
      ++j;
    const bool rises = i > first && s[i - 1] < s[i];
    const bool falls = j < last && s[j + 1] < s[i];
    if (rises && falls) {
      double left_low = s[i];
      for (std::size_t k = i; k-- > first && s[k] <= s[i];)
        left_low = std::min(left_low, s[k]);
      double right_low = s[i];
      for (std::size_t k = j + 1; k <= last && s[k] <= s[i]; ++k)
        right_low = std::min(right_low, s[k]);
      if (s[i] - std::max(left_low, right_low) >= min_prominence)
        peaks.push_back(i + (j - i) / 2);
    }
    i = j + 1;
  }
  return peaks;
}

}  // namespace egoreach::metrics
