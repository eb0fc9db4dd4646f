#pragma once
// The distortion D applied to every egocentric displacement vector v_i (SPEC section 3,
// thesis chapter 3): a radial function, D(v) = unit(v) * f(|v|), so a direction is never
// changed and a touch (v = 0) stays a touch at any gain.
// Units: v in metres, in any frame (D is radial, so it commutes with rotations); gains in
// dB with the thesis's convention factor = 10^(gain_db / 10) (not the 20 log10 of
// amplitudes): +3 dB ~ x2 (amplified), -3 dB ~ x0.5 (hindered).

#include <string>

#include <glm/vec3.hpp>

#include "egoreach/core/result.h"

namespace egoreach {

// The product's range of distortion parameters. Every entry point a person fills in
// (command options; prescriptions) refuses values outside it: beyond it the displayed arm
// is no longer a movement of the patient (+20 dB is x100), and float arithmetic breaks
// down long before a finite 400 dB (x1e40).
inline constexpr double kMaxAbsGainDb = 20.0;               // x0.01 to x100
inline constexpr double kMaxAbsExponentialStrength = 10.0;  // exponent 2^-s in [1/1024, 1024]
inline constexpr double kMaxAbsCosineStrengthM = 1.0;
inline constexpr double kMinActionRangeM = 0.01;
inline constexpr double kMaxActionRangeM = 2.0;

enum class DistortionKind {
  kLinearGain,   // f(d) = d * 10^(gain_db / 10), everywhere
  kExponential,  // f(d) = a_r * (d / a_r)^(2^-s) for d <= a_r, d beyond
  kCosine,       // f(d) = (s / 2) * (1 - cos(2 pi d / a_r)) + d for d <= a_r, d beyond
};

struct Distortion {
  DistortionKind kind = DistortionKind::kLinearGain;
  double gain_db = 0.0;         // kLinearGain only
  double strength = 0.0;        // kExponential: dimensionless s; kCosine: s in metres
  double action_range_m = 0.0;  // range-limited kinds: a_r > 0; beyond it D is the identity

  static Distortion identity();
  // Any finite gain; 0 dB is the identity.
  static Distortion linear_gain(double gain_db);
  // s > 0 amplifies near the body, s < 0 hinders, s = 0 is the identity. Errors when s or
  // a_r is not finite or a_r <= 0.
  static Result<Distortion> exponential(double strength, double action_range_m);
  // Same parameter checks. |s| > a_r / pi is accepted but makes the hand move backwards
  // somewhere in the range: show cosine_backward_warning() to the therapist. Beyond that,
  // s < -a_r / 2 makes f negative mid-range (the virtual hand crosses to the other side of
  // the surface element), which the same warning covers.
  static Result<Distortion> cosine(double strength_m, double action_range_m);

  // True when D(v) = v for every v (0 dB, or zero strength).
  bool is_identity() const;

  // f: the distorted distance (metres) for a distance_m >= 0. Range-limited kinds are the
  // identity for distance_m > a_r, and f(a_r) = a_r so D is continuous there. (The
  // thesis's equation 3.3 multiplies by |v| once more: a typo, f already is a distance.)
  float distorted_distance_m(float distance_m) const;

  // D(v) = unit(v) * f(|v|), with D(0) = 0 exactly. Range-limited kinds compute in double
  // so that tiny vectors near a contact neither overflow nor lose their direction.
  glm::vec3 apply(glm::vec3 v_m) const;
};

// 10^(gain_db / 10): +3 dB -> 1.99526, -3 dB -> 0.501187.
double gain_factor(double gain_db);

// A dB value as a person reads it, always with its factor: "+3.0 dB (x2.0)",
// "-3.0 dB (x0.50)", "+9.0 dB (x7.9)", "0.0 dB (x1.0)". Factors >= 1 show one decimal,
// smaller factors two significant digits. Independent of the C locale.
std::string format_gain(double gain_db);

// Non-empty text for the therapist when a cosine strength makes the virtual hand move
// backwards (f' < 0 somewhere in the range). f'(d) = 1 + s pi / a_r sin(2 pi d / a_r) has
// minimum 1 - |s| pi / a_r, so that is |s| > a_r / pi (negative strengths mirror positive
// ones). Empty otherwise, and for parameters Distortion::cosine() rejects (it reports them).
std::string cosine_backward_warning(double strength_m, double action_range_m);

}  // namespace egoreach
