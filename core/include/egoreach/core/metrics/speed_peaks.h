#pragma once
// Speed peaks of a reach (a count of submovements, Kinarm's "number of speed peaks"). A
// peak is a local maximum of the speed of at least min_peak_fraction x the peak speed; two
// neighbouring maxima count as separate peaks only when the speed between them dips by at
// least min_prominence_fraction x the peak speed below the smaller of the two, so that
// tracking jitter on one bell does not count as several. Speeds in m/s.

#include <cstddef>
#include <span>
#include <vector>

namespace egoreach::metrics {

struct SpeedPeakRule {
  double min_peak_fraction = 0.1;
  double min_prominence_fraction = 0.05;
};

// Sample indices of the peaks in [first, last] (inclusive), in time order; each is the
// highest sample of its merged group.
std::vector<std::size_t> find_speed_peaks(std::span<const double> speed_m_per_s, std::size_t first,
                                          std::size_t last, const SpeedPeakRule& rule);

}  // namespace egoreach::metrics
