#pragma once
// A seeded random source so that a calibration run, a simulated patient or a study can be
// replayed exactly. std::mt19937_64 is fully specified by the standard, but the
// distributions of <random> are not (their output differs between standard libraries), so
// the conversions to [0, 1) and to an index are written here.

#include <cstddef>
#include <cstdint>
#include <random>

namespace egoreach::calibration {

class SeededRng {
 public:
  explicit SeededRng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1), from the top 53 bits of one draw.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  // Uniform integer in [0, n), n > 0, by rejection so that no index is favoured.
  std::size_t index(std::size_t n) {
    const std::uint64_t range = static_cast<std::uint64_t>(n);
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
    std::uint64_t draw = engine_();
    while (draw >= limit)
      draw = engine_();
    return static_cast<std::size_t>(draw % range);
  }

  // A seed for a child generator, so independent streams derive from one seed.
  std::uint64_t next_seed() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace egoreach::calibration
