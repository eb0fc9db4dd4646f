#pragma once
// The onset/offset rule of a reach, as data stored with every result. With the threshold
// speed_threshold_fraction x the peak speed of the analysed window:
// - onset: the first sample of the rise that leads to the peak, i.e. searching backwards
//   from the peak, the sample after the last one below the threshold (Kinarm's rule), so
//   residual motion at the window's start (the hand still settling on the previous target)
//   is not counted as the reach;
// - offset: the last sample above the threshold in the window, so that corrective
//   submovements after the peak, even after a short pause, stay part of the reach.
// Speeds in m/s.

#include <cstddef>
#include <span>
#include <string>

#include "egoreach/core/result.h"

namespace egoreach::metrics {

struct MovementRule {
  double speed_threshold_fraction = 0.05;  // of the peak speed, in [0, 1)
};

// "speed >= 5% of peak speed: onset = first such sample, offset = last such sample"
std::string describe(const MovementRule& rule);

struct MovementWindow {
  std::size_t onset = 0;   // sample index
  std::size_t peak = 0;    // sample of the peak speed
  std::size_t offset = 0;  // sample index, >= onset
};

// Errors when the window is empty, the speed is zero everywhere (no movement) or the
// fraction is outside [0, 1).
Result<MovementWindow> find_movement(std::span<const double> speed_m_per_s,
                                     const MovementRule& rule);

}  // namespace egoreach::metrics
