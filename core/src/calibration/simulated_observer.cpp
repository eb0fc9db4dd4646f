#include "egoreach/core/calibration/simulated_observer.h"

namespace egoreach::calibration {

SimulatedObserver::SimulatedObserver(const PsychometricFunction& function, double criterion_bias_db,
                                     std::uint64_t seed)
    : function_(function), criterion_bias_db_(criterion_bias_db), rng_(seed) {}

double SimulatedObserver::probability_no(double level_db) const {
  return function_.probability_no(level_db - criterion_bias_db_);
}

double SimulatedObserver::reported_threshold_db() const {
  return function_.threshold_db + criterion_bias_db_;
}

Answer SimulatedObserver::respond(double level_db) {
  return rng_.uniform01() < probability_no(level_db) ? Answer::no : Answer::yes;
}

}  // namespace egoreach::calibration
