#pragma once
// A detection threshold as every estimator reports it: the level |gamma| (dB) at which the
// patient answers "no" half of the time, its standard error and the trials behind it.
// When the answers cannot locate that level (they never cross from "yes" to "no" inside
// the levels presented, or the estimate sits on a bound of the range), the estimate is
// censored: jnd_db is then the bound the answers support, the JND lying below it
// (Censoring::below: the distortion was noticed down to there) or above it
// (Censoring::above: it went unnoticed up to there), and se_db is NaN.

namespace egoreach::calibration {

enum class Censoring { none, below, above };

// "", "below", "above"
inline const char* to_string(Censoring censoring) {
  switch (censoring) {
    case Censoring::below:
      return "below";
    case Censoring::above:
      return "above";
    case Censoring::none:
      break;
  }
  return "";
}

// The censoring as a number, for lists of named values: -1 below, 0 none, +1 above.
inline double censoring_value(Censoring censoring) {
  return censoring == Censoring::below ? -1.0 : censoring == Censoring::above ? 1.0 : 0.0;
}
inline Censoring censoring_from_value(double value) {
  return value < -0.5 ? Censoring::below : value > 0.5 ? Censoring::above : Censoring::none;
}

struct JndEstimate {
  double jnd_db = 0.0;  // |gamma| in dB, P(no) = 0.5; the bound when censored
  double se_db = 0.0;   // standard error in dB; NaN when the data cannot give one
  int trials = 0;       // answered trials the estimate uses
  Censoring censoring = Censoring::none;
};

}  // namespace egoreach::calibration
