#pragma once
// A detection threshold as every estimator reports it: the level |gamma| (dB) at which the
// patient answers "no" half of the time, its standard error and the trials behind it.

namespace egoreach::calibration {

struct JndEstimate {
  double jnd_db = 0.0;  // |gamma| in dB, P(no) = 0.5
  double se_db = 0.0;   // standard error in dB; NaN when the data cannot give one
  int trials = 0;       // answered trials the estimate uses
};

}  // namespace egoreach::calibration
