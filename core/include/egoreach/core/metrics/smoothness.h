#pragma once
// Smoothness of a reach (SPEC section 4):
// - SPARC, the spectral arc length of Balasubramanian, Melendez-Calderon, Roby-Brami and
//   Burdet (J. NeuroEng. Rehabil. 2015): the arc length of the normalised Fourier magnitude
//   spectrum of the speed profile, over frequencies up to the cut-off and trimmed to where
//   the magnitude is above the amplitude threshold, with frequency normalised by that band.
//   The FFT is zero-padded to 2^(ceil(log2 N) + pad_level) points, as in their code.
//   Dimensionless, <= 0; closer to 0 is smoother; invariant to amplitude and duration.
// - log dimensionless jerk (same paper, after Hogan & Sternad 2009):
//   LDLJ = -ln( T^3 / v_peak^2 * integral over the reach of |d^2 v / dt^2|^2 dt ), v the
//   velocity vector, T the movement time, v_peak the peak speed. Dimensionless; a
//   minimum-jerk reach gives -ln(720 / 1.875^2) = -5.32 over its whole duration.

#include <cstddef>
#include <span>

#include <glm/vec3.hpp>

#include "egoreach/core/result.h"

namespace egoreach::metrics {

struct SparcParams {
  int pad_level = 4;
  double cutoff_hz = 10.0;
  double amplitude_threshold = 0.05;  // of the spectrum's peak magnitude
};

// speed_m_per_s: the reach's speed profile, uniformly sampled at sample_rate_hz. Errors on
// fewer than 2 samples, a zero profile, a non-positive rate or parameters out of range.
Result<double> sparc(std::span<const double> speed_m_per_s, double sample_rate_hz,
                     const SparcParams& params);

// velocity_m_per_s: uniformly sampled every sample_interval_s over the whole recording
// (samples outside the reach improve the derivatives at its ends); the reach is samples
// [first, last]. Errors when the window has fewer than 3 samples or no speed.
Result<double> log_dimensionless_jerk(std::span<const glm::dvec3> velocity_m_per_s,
                                      double sample_interval_s, std::size_t first,
                                      std::size_t last);

}  // namespace egoreach::metrics
