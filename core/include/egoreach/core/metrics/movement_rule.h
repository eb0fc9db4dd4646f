#pragma once
// The onset/offset rule of a reach, as data stored with every result (SPEC section 4: a
// reach is the whole movement with every submovement). On the speed of the filtered
// positions (position_filter.h), with the threshold speed_threshold_fraction x the peak
// speed of the analysed window:
// - a stretch is a run of consecutive samples at or above the threshold; it is sustained
//   when it lasts at least min_duration_s (from its first to its last sample), so that a
//   tracking glitch or a twitch of the resting hand is not a movement;
// - onset = the first sample of the first sustained stretch, offset = the last sample of
//   the last one: the same rule read forwards and backwards in time, so a slow primary
//   movement, a pause and a faster correction are kept whatever their order;
// - a sustained stretch touching an edge of the window whose fastest sample is that edge
//   is the tail of a movement outside the window (the hand still settling from the
//   previous target when the window opens, or already leaving when it closes): it is left
//   out, unless no other sustained stretch exists. Motion still slowing down into the
//   window's end (or speeding up from its start) has its fastest sample inside and stays.
// Speeds in m/s, durations in seconds.

#include <cstddef>
#include <span>
#include <string>

#include "egoreach/core/result.h"

namespace egoreach::metrics {

struct MovementRule {
  double speed_threshold_fraction = 0.05;  // of the window's peak speed, in [0, 1)
  double min_duration_s = 0.1;             // of a sustained stretch, >= 0
};

// "speed >= 5% of peak speed for at least 0.1 s: onset = first sample of the first such
// stretch, offset = last sample of the last one; ..." (the whole rule, for stored data)
std::string describe(const MovementRule& rule);

struct MovementWindow {
  std::size_t onset = 0;   // sample index
  std::size_t peak = 0;    // sample of the peak speed in [onset, offset]
  std::size_t offset = 0;  // sample index, >= onset
};

// speed_m_per_s sampled every interval_s. Errors when the window is empty, the speed is
// zero everywhere (no movement: at most 1e-9 m/s, the filter's rounding), no stretch lasts
// min_duration_s, or a rule field is out of range.
Result<MovementWindow> find_movement(std::span<const double> speed_m_per_s, double interval_s,
                                     const MovementRule& rule);

}  // namespace egoreach::metrics
