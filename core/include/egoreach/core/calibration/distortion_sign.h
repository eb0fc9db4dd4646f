#pragma once
// The sign of a distortion gain: amplify (gamma > 0 dB, the movement looks larger) or
// hinder (gamma < 0 dB). Staircases and JNDs work on |gamma| and carry the sign beside it.

namespace egoreach::calibration {

enum class DistortionSign { amplify, hinder };

// +1 for amplify, -1 for hinder: gain_db = sign_factor(sign) * level_db.
inline double sign_factor(DistortionSign sign) {
  return sign == DistortionSign::amplify ? 1.0 : -1.0;
}

inline const char* to_string(DistortionSign sign) {
  return sign == DistortionSign::amplify ? "amplify" : "hinder";
}

}  // namespace egoreach::calibration
