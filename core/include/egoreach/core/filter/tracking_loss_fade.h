#pragma once
// A weight in [0, 1] for the distortion while tracking comes and goes (SPEC section 3:
// when tracking is lost, the distortion fades to identity). A progress p moves linearly
// towards 0 at 1 / fade_out_s while tracking is lost and towards 1 at 1 / fade_in_s while
// it is present; the weight is smoothstep(p) = p^2 (3 - 2 p), so a full fade takes
// exactly the stated duration, starts and ends with zero slope, and never jumps (a loss
// in the middle of a fade-in turns around from the current value).
// Units: seconds. Nothing is allocated.
// Opt-in: nothing in core applies it unless the caller asks (batch processing of motion
// files runs unfiltered by default).

namespace egoreach {

class TrackingLossFade {
 public:
  // Durations >= 0; 0 switches at once.
  TrackingLossFade(double fade_out_s, double fade_in_s);

  // Advances to timestamp_s with the tracking state of that sample and returns the
  // weight. The first sample (after construction or reset) sets the weight to 1 if
  // tracked, 0 otherwise: there is no earlier visible state to fade from. A timestamp not
  // after the previous one leaves the weight unchanged.
  float update(bool tracked, double timestamp_s);
  float weight() const;
  void reset();

 private:
  double fade_out_s_;
  double fade_in_s_;
  double progress_ = 1.0;  // p in [0, 1]
  double last_timestamp_s_ = 0.0;
  bool has_sample_ = false;
};

}  // namespace egoreach
