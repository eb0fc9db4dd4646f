#pragma once
// The 1-euro filter (Casiez, Roussel & Vogel, CHI 2012) for a 3-D point: a low-pass
// filter whose cutoff rises with speed, so a slow hand is steadied (little jitter) and a
// fast hand is followed closely (little lag). Used on the virtual hand, whose egocentric
// weights can change abruptly when it sweeps past mesh edges (SPEC section 3).
//
// Per sample, with dt the time since the previous sample and alpha(fc) = r / (r + 1),
// r = 2 pi fc dt:
//   dx_hat = alpha(d_cutoff) * (x - x_prev) / dt + (1 - alpha(d_cutoff)) * dx_hat_prev
//   fc     = min_cutoff + beta * |dx_hat|
//   x_hat  = alpha(fc) * x + (1 - alpha(fc)) * x_hat_prev
// x_prev is the previous RAW sample, as in the authors' reference code: the derivative is
// the input's speed, not its distance to the lagging output. The speed |dx_hat| is the
// Euclidean norm of the vector derivative, so all three axes share one cutoff and the
// filter does not depend on the orientation of the frame.
// Units: positions in metres (any frame, kept constant between samples), timestamps in
// seconds, cutoffs in Hz, beta in Hz per (m/s). Nothing is allocated.
// Opt-in: nothing in core applies it unless the caller asks (batch processing of motion
// files runs unfiltered by default).

#include <glm/vec3.hpp>

namespace egoreach {

struct OneEuroParams {
  float min_cutoff_hz = 1.0f;  // cutoff at rest: lower = steadier, more lag
  float beta = 0.0f;           // speed coefficient: higher = less lag when moving
  float d_cutoff_hz = 1.0f;    // cutoff of the speed estimate
};

class OneEuroFilter {
 public:
  explicit OneEuroFilter(OneEuroParams params = {});

  // Filters the sample taken at timestamp_s. The first sample (after construction or
  // reset) passes through. A timestamp not after the previous one is ignored and the
  // previous output returned, so a repeated frame cannot divide by zero.
  glm::vec3 filter(glm::vec3 x_m, double timestamp_s);
  // Forgets the history: the next sample passes through.
  void reset();

  const OneEuroParams& params() const { return params_; }

 private:
  OneEuroParams params_;
  glm::vec3 x_prev_m_{0.0f};  // last raw sample
  glm::vec3 x_hat_m_{0.0f};
  glm::vec3 dx_hat_m_per_s_{0.0f};
  double last_timestamp_s_ = 0.0;
  bool has_sample_ = false;
};

}  // namespace egoreach
