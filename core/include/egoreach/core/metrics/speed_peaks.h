#pragma once
// Speed peaks of a reach (a count of submovements, Kinarm's "speed maxima count"), on the
// speed of the filtered positions. A peak is a local maximum of the speed, lower samples on
// both sides (a plateau counts once, at its middle; a window edge is never a peak), whose
// topographic prominence is at least min_prominence_fraction x the reach's peak speed.
// The prominence of a maximum is how far the speed must drop from it before reaching a
// higher maximum or the window's edge, on the side where that drop is smaller: its height
// above the higher of the lowest speeds on its left and on its right, each searched up to
// the nearest higher sample (as scipy.signal.peak_prominences). Tracking jitter on one bell
// has a small prominence and does not count, a correction after a dip or a full stop does;
// the rule reads the same forwards and backwards in time. Speeds in m/s.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace egoreach::metrics {

struct SpeedPeakRule {
  double min_prominence_fraction = 0.1;  // of the reach's peak speed, in (0, 1]
};

// "local speed maxima with a prominence >= 10% of peak speed"
std::string describe(const SpeedPeakRule& rule);

// Sample indices of the peaks in [first, last] (inclusive), in time order.
std::vector<std::size_t> find_speed_peaks(std::span<const double> speed_m_per_s, std::size_t first,
                                          std::size_t last, const SpeedPeakRule& rule);

}  // namespace egoreach::metrics
