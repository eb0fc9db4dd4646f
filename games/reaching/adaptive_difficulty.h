#pragma once
// Adaptive difficulty toward a target success rate: Kaernbach's weighted up-down rule
// (Perception & Psychophysics 1991). After a success the level rises by step x (1 - p),
// after a failure it falls by step x p, p the target success rate; at the level where the
// success probability is p the expected change p step (1 - p) - (1 - p) step p is zero, so
// the level settles where the patient succeeds p of the time. Levels stay in [min, max].
// The unit is the caller's (the reaching game: the reach distance as a fraction of arm
// length).

#include "egoreach/core/result.h"

namespace egoreach::games {

struct DifficultyRule {
  double start = 0.6;
  double min = 0.4;
  double max = 1.0;
  double step = 0.1;                 // > 0
  double target_success_rate = 0.7;  // in (0, 1)
};

// Errors naming the field: min > max, a start outside [min, max], a non-positive step, a
// rate outside (0, 1), non-finite values.
Status validate(const DifficultyRule& rule);

class AdaptiveDifficulty {
 public:
  // Precondition: validate(rule).
  explicit AdaptiveDifficulty(const DifficultyRule& rule) : rule_(rule), level_(rule.start) {}
  double level() const { return level_; }
  void record(bool success);

 private:
  DifficultyRule rule_;
  double level_;
};

}  // namespace egoreach::games
