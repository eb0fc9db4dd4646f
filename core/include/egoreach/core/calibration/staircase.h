#pragma once
// A general up/down staircase on the distortion level |gamma| (dB), with the classic
// semantics of Levitt (1971) as PsychoPy's StairHandler implements them (SPEC section 5):
// - "no" (distortion noticed) counts towards a step DOWN, "yes" towards a step UP;
// - until the first reversal every answer moves the level (1-up/1-down); after it, the
//   level moves down after n_down consecutive "no" and up after n_up consecutive "yes"
//   (the count restarts after every move and whenever the answer changes);
// - a reversal is counted on the trial whose answer changes the direction of movement and
//   is recorded at the level presented on that trial; the first move is never a reversal;
// - step_sizes_db[r] is the step after r reversals (the last entry is kept): the step
//   changes on the reversal trial itself, so the move it causes already uses the new step;
// - levels are kept in [min_db, max_db]. BoundRule::clamp (PsychoPy) clamps the move and
//   still counts its direction; BoundRule::hold (the thesis: "No at 0 dB changes nothing")
//   makes an answer that would step outwards from a bound neither a move nor a reversal;
// - the staircase ends after stop_reversals reversals and/or stop_trials trials (the stop
//   rule), and in any case (SPEC section 8: every run ends) after max_trials trials, or
//   when stop_at_bound answers in a row at a bound ask to go past it ("yes" at max_db, "no"
//   at min_db): the answers then say the JND lies beyond that bound, and more trials there
//   would only tire the patient. Levels always stay in a finite range: max_db defaults to
//   kDefaultMaxLevelDb.
// A rule with n_up = n_down converges on P(no) = 0.5 by symmetry, so its reversal mean is
// the JND; Levitt's 1-up/n-down rules converge on P(no) = 0.5^(1/n) (0.794 for n = 3), for
// which the psychometric fit gives the JND instead.

#include <string>
#include <vector>

#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/result.h"

namespace egoreach::calibration {

// The default top of the level range: 20 dB (x100), the highest start level the calibration
// game accepts and far above any safety limit of the gain.
inline constexpr double kDefaultMaxLevelDb = 20.0;

enum class StopRule {
  any,  // ends at the first criterion met
  all,  // ends when every enabled criterion is met
};

enum class BoundRule {
  clamp,  // a move past a bound is clamped to it and counts as a move (PsychoPy)
  hold,   // an outward move from a bound is ignored: neither a move nor a reversal (thesis)
};

// The defaults are the thesis staircase (thesis_staircase_config(9.0)).
struct StaircaseConfig {
  double start_db = 9.0;                         // first level, |gamma| in dB
  std::vector<double> step_sizes_db{0.5, 0.25};  // step after 0, 1, 2... reversals (dB, > 0)
  int n_up = 1;    // consecutive "yes" that raise the level (after the first reversal)
  int n_down = 1;  // consecutive "no" that lower it (after the first reversal)
  double min_db = 0.0;
  double max_db = kDefaultMaxLevelDb;  // finite
  BoundRule at_bound = BoundRule::hold;
  int stop_reversals = 7;  // 0 disables the reversal criterion
  int stop_trials = 20;    // 0 disables the trial criterion
  StopRule stop = StopRule::any;
  int max_trials = 200;   // hard cap, whatever the stop rule (>= stop_trials)
  int stop_at_bound = 5;  // answers in a row pushing past a bound that end the run; 0: never
};

// The thesis staircase (thesis section 4.4.1) starting at start_db (0 or 9 dB there):
// steps 0.5 then 0.25 dB, 1-up/1-down, floor 0 dB with "hold", 7 reversals or 20 trials;
// the product's bounds: at most kDefaultMaxLevelDb, 200 trials, 5 answers past a bound.
StaircaseConfig thesis_staircase_config(double start_db);

// Errors naming the field: non-positive or missing steps, n_up/n_down < 1, min > max, a
// non-finite bound, a start outside [min, max], negative criteria, no stop criterion at
// all, max_trials < 1 or below stop_trials, a negative stop_at_bound.
Status validate(const StaircaseConfig& config);

// Why a staircase ended.
enum class StaircaseEnd {
  running,
  stop_rule,   // stop_reversals and/or stop_trials met, as `stop` asks
  trial_cap,   // max_trials trials before the stop rule was met
  at_minimum,  // stop_at_bound answers in a row asked for a level below min_db
  at_maximum,  // stop_at_bound answers in a row asked for a level above max_db
};

struct StaircaseTrial {
  double level_db = 0.0;  // level presented
  Answer answer = Answer::yes;
  bool moved = false;          // the answer changed the next level (or direction, if clamped)
  bool reversal = false;       // this trial is a reversal, recorded at level_db
  double next_level_db = 0.0;  // level of the following trial
};

class UpDownStaircase {
 public:
  static Result<UpDownStaircase> create(const StaircaseConfig& config);

  bool finished() const { return end_ != StaircaseEnd::running; }
  StaircaseEnd end() const { return end_; }
  // The level (|gamma| in dB) to present next.
  double current_level_db() const { return level_db_; }
  // The step the next move will use.
  double current_step_db() const { return step_db_; }
  // Records the answer to the trial at current_level_db(). Precondition: !finished().
  void record(Answer answer);

  const StaircaseConfig& config() const { return config_; }
  const std::vector<StaircaseTrial>& trials() const { return trials_; }
  const std::vector<double>& reversal_levels_db() const { return reversals_db_; }

 private:
  enum class Direction { none, up, down };
  explicit UpDownStaircase(const StaircaseConfig& config);
  bool stop_rule_met() const;

  StaircaseConfig config_;
  double level_db_ = 0.0;
  double step_db_ = 0.0;
  Direction direction_ = Direction::none;
  Answer run_answer_ = Answer::yes;
  int run_length_ = 0;    // consecutive equal answers since the last move
  int bound_pushes_ = 0;  // consecutive answers asking to go past the bound presented
  StaircaseEnd end_ = StaircaseEnd::running;
  std::vector<StaircaseTrial> trials_;
  std::vector<double> reversals_db_;
};

// Why `staircase` ended, for the user: "stop rule met (7 reversals and 13 trials; stop on
// 7 reversals or 20 trials, 0 = unused)", "the cap of 200 trials was reached before the stop
// rule (...)", "5 answers in a row asked for more than the maximum 20 dB (...)". Empty while
// it runs.
std::string describe_end(const UpDownStaircase& staircase);

// JND = mean of the last `last_k` reversal levels (k >= 1); with fewer reversals, the mean of
// those there are. se = sample standard deviation of the levels used / sqrt(count), NaN with
// fewer than two reversals. Censored (se NaN) when the answers never crossed: with no
// reversal, below the lowest level presented if the level only went down (or every answer
// was "no"), above the highest one if it only went up; and when the run ended at a bound
// (StaircaseEnd::at_minimum / at_maximum), below / above that bound. Error when no trial
// was run.
Result<JndEstimate> estimate_from_reversals(const UpDownStaircase& staircase, int last_k);

}  // namespace egoreach::calibration
