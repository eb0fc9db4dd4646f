#include "egoreach/core/distortion/distortion.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace egoreach {

namespace {

Status check_range_limited(const char* kind, double strength, double action_range_m) {
  if (!std::isfinite(strength)) {
    return make_error(std::string(kind) + " distortion: strength must be finite");
  }
  if (!std::isfinite(action_range_m) || action_range_m <= 0.0) {
    return make_error(std::string(kind) + " distortion: action range must be a positive " +
                      "finite distance in metres, got " + std::to_string(action_range_m));
  }
  return {};
}

// f in double, for d >= 0.
double distorted_distance(const Distortion& distortion, double d) {
  switch (distortion.kind) {
    case DistortionKind::kLinearGain:
      return d * gain_factor(distortion.gain_db);
    case DistortionKind::kExponential: {
      const double a_r = distortion.action_range_m;
      if (d > a_r) {
        return d;
      }
      return a_r * std::pow(d / a_r, std::exp2(-distortion.strength));
    }
    case DistortionKind::kCosine: {
      const double a_r = distortion.action_range_m;
      if (d > a_r) {
        return d;
      }
      return 0.5 * distortion.strength * (1.0 - std::cos(2.0 * std::numbers::pi * d / a_r)) + d;
    }
  }
  return d;
}

// Appends `value` with `decimals` fixed decimals; std::to_chars ignores the C locale, which
// a Qt application sets from the environment (a German locale would print "2,0").
void append_fixed(std::string& out, double value, int decimals) {
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                       std::chars_format::fixed, decimals);
  assert(ec == std::errc());
  out.append(buffer.data(), end);
}

}  // namespace

Distortion Distortion::identity() {
  return Distortion{};
}

Distortion Distortion::linear_gain(double gain_db) {
  assert(std::isfinite(gain_db));
  Distortion distortion;
  distortion.kind = DistortionKind::kLinearGain;
  distortion.gain_db = gain_db;
  return distortion;
}

Result<Distortion> Distortion::exponential(double strength, double action_range_m) {
  if (Status status = check_range_limited("exponential", strength, action_range_m); !status) {
    return make_error(status.error());
  }
  Distortion distortion;
  distortion.kind = DistortionKind::kExponential;
  distortion.strength = strength;
  distortion.action_range_m = action_range_m;
  return distortion;
}

Result<Distortion> Distortion::cosine(double strength_m, double action_range_m) {
  if (Status status = check_range_limited("cosine", strength_m, action_range_m); !status) {
    return make_error(status.error());
  }
  Distortion distortion;
  distortion.kind = DistortionKind::kCosine;
  distortion.strength = strength_m;
  distortion.action_range_m = action_range_m;
  return distortion;
}

bool Distortion::is_identity() const {
  return kind == DistortionKind::kLinearGain ? gain_db == 0.0 : strength == 0.0;
}

float Distortion::distorted_distance_m(float distance_m) const {
  assert(distance_m >= 0.0f);
  return static_cast<float>(distorted_distance(*this, static_cast<double>(distance_m)));
}

glm::vec3 Distortion::apply(glm::vec3 v_m) const {
  if (is_identity()) {
    return v_m;
  }
  // The pipeline calls this for every surface element of every effector each frame: the
  // linear gain needs no length, and the exponential's scale f(d) / d = (d / a_r)^(e - 1)
  // is one exp and one log rather than a pow and a division.
  if (kind == DistortionKind::kLinearGain) {
    return v_m * static_cast<float>(gain_factor(gain_db));
  }
  const glm::dvec3 v(v_m);
  const double d = glm::length(v);
  if (d == 0.0 || d > action_range_m) {
    return v_m;
  }
  if (kind == DistortionKind::kExponential) {
    const double exponent = std::exp2(-strength);
    return glm::vec3(v * std::exp((exponent - 1.0) * std::log(d / action_range_m)));
  }
  return glm::vec3(v * (distorted_distance(*this, d) / d));
}

// exp(g ln10 / 10) = 10^(g / 10), three times cheaper than std::pow.
double gain_factor(double gain_db) {
  return std::exp(gain_db * (std::numbers::ln10 / 10.0));
}

std::string format_gain(double gain_db) {
  if (!std::isfinite(gain_db)) {
    return "invalid gain";
  }
  std::string out;
  // One decimal in dB; a value that rounds to zero is shown unsigned ("0.0", not "-0.0").
  const double rounded_db = std::round(gain_db * 10.0) / 10.0;
  if (rounded_db > 0.0) {
    out += '+';
  }
  append_fixed(out, rounded_db == 0.0 ? 0.0 : rounded_db, 1);
  out += " dB (x";
  const double factor = gain_factor(gain_db);
  if (factor >= 0.995) {  // rounds to at least 1.0 with one decimal
    append_fixed(out, factor, 1);
  } else {
    // Two significant digits: 0.50, 0.10, 0.050 (capped so absurd gains stay printable).
    // The 1e-9 keeps exact powers of ten (log10 may return -0.99999...) at two digits.
    const double magnitude = std::floor(std::log10(factor) + 1e-9);
    const int decimals = static_cast<int>(std::min(12.0, 1.0 - magnitude));
    append_fixed(out, factor, decimals);
  }
  out += ')';
  return out;
}

std::string cosine_backward_warning(double strength_m, double action_range_m) {
  if (!check_range_limited("cosine", strength_m, action_range_m)) {
    return {};
  }
  const double limit_m = action_range_m / std::numbers::pi;
  if (std::abs(strength_m) <= limit_m) {
    return {};
  }
  std::string text = "Cosine strength ";
  append_fixed(text, strength_m, 3);
  text += " m exceeds action range / pi = ";
  append_fixed(text, limit_m, 3);
  text +=
      " m: the virtual hand will move backwards against the real movement before rejoining "
      "it.";
  return text;
}

}  // namespace egoreach
