#pragma once
// A dwell: a condition (the hand on a target) that must hold continuously for a duration
// before it counts. Time is passed in (seconds, any monotonic clock the caller owns: the
// game's frame clock, a recording's timestamps, a test's fake clock); nothing here reads
// the system clock.

#include <optional>

namespace egoreach::task {

class DwellTimer {
 public:
  explicit DwellTimer(double required_s = 0.0) : required_s_(required_s) {}

  // Feeds the condition at time_s (non-decreasing). Returns true once it has held for
  // required_s without interruption; stays true until reset(). An interruption restarts the
  // count at the next time the condition holds.
  bool update(bool condition, double time_s);
  void reset();
  void reset(double required_s);

  bool done() const { return done_at_s_.has_value(); }
  // When the dwell completed (the first update at which it had held long enough).
  std::optional<double> done_at_s() const { return done_at_s_; }
  // When the current uninterrupted hold began, if the condition holds.
  std::optional<double> held_since_s() const { return held_since_s_; }
  double required_s() const { return required_s_; }

 private:
  double required_s_;
  std::optional<double> held_since_s_;
  std::optional<double> done_at_s_;
};

}  // namespace egoreach::task
