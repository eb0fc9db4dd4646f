#pragma once
// Format 2 of the motion recording, shared by its encoder and decoder: the layout, what a
// decoder accepts, and the quantised values' reconstruction, which both sides compute
// with the same code so that the encoder knows exactly what the decoder will rebuild.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/result.h"
#include "egoreach/db/motion_format.h"
#include "rotation_vector.h"

namespace egoreach::db::detail {

// Format 2 layout (docs/database.md):
//   header   "EGMO" | u16 version (2) | u16 joints J | u32 frames F | u32 payload bytes P
//            | u32 compressed bytes C
//   C bytes  one zstd frame holding the P payload bytes
//   trailer  u32 CRC-32 (zlib's) of every byte before it
// The payload: u8 flags | u8 translation step exponent | u16 chunk frames, J joints
// { u16 parent | f32 x3 rest offset | u8 rotation step exponent | u8 name length | name },
// f64 time of frame 0 (when F > 0), then chunks of up to `chunk frames` frames:
// one time residual per frame, then per joint a u8 of flags and its residuals.
constexpr char kMagic[4] = {'E', 'G', 'M', 'O'};
constexpr std::size_t kHeaderBytes = 20;
constexpr std::size_t kTrailerBytes = 4;
constexpr std::uint16_t kRootParent = 0xffff;
constexpr std::uint8_t kSkeletonInferred = 1;

// Joint flags in a chunk.
constexpr std::uint8_t kTranslationStored = 1;
constexpr std::uint8_t kRotationLinear = 2;     // else each value predicted by the previous
constexpr std::uint8_t kTranslationLinear = 4;  // linear: predicted from the previous two
constexpr std::uint8_t kKnownJointFlags = 7;

// Inputs beyond this (or not finite) are replaced; it also bounds the decoder's integers.
constexpr double kMaxPosition_m = 1000.0;

// What a decoder accepts.
constexpr int kMinExponent = 4;
constexpr int kMaxRotationExponent = 24;
constexpr int kMaxTranslationExponent = 20;
constexpr std::size_t kMaxPayloadBytes = std::size_t{1} << 28;  // hours of a full rig

// Times are stored in microseconds from the first frame's: within 0.5 us.
constexpr double kMicrosecond_s = 1e-6;
constexpr std::int64_t kMaxMicroseconds = std::int64_t{1} << 52;

inline double step_of(int exponent) {
  return std::ldexp(1.0, -exponent);
}

// A joint as the decoder reconstructs it, in the world frame.
struct JointState {
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 position_m{0.0};
};

// The one composition both the encoder and the decoder use, so that the encoder's idea of
// the decoded parent is exact.
inline JointState compose(const JointState& parent, const glm::dquat& local_rotation,
                          const glm::dvec3& local_translation_m) {
  return {glm::normalize(parent.rotation * local_rotation),
          parent.position_m + parent.rotation * local_translation_m};
}

inline glm::dquat dequantise_rotation(const std::array<std::int64_t, 3>& q, double step) {
  return detail::rotation_from_vector(
      glm::dvec3(static_cast<double>(q[0]), static_cast<double>(q[1]), static_cast<double>(q[2])) *
      step);
}

inline glm::dvec3 dequantise_translation(const std::array<std::int64_t, 3>& q, double step) {
  return glm::dvec3(static_cast<double>(q[0]), static_cast<double>(q[1]),
                    static_cast<double>(q[2])) *
         step;
}

// The previous two values of a quantised 3-vector stream, per axis.
struct History {
  std::array<std::int64_t, 3> last{0, 0, 0};
  std::array<std::int64_t, 3> before{0, 0, 0};
  void push(const std::array<std::int64_t, 3>& v) {
    before = last;
    last = v;
  }
};

// The prediction of the next value from the previous one (delta) or two (linear).
inline std::int64_t predict(std::int64_t last, std::int64_t before, bool linear) {
  return linear ? 2 * last - before : last;
}

inline bool within(std::int64_t v, std::int64_t bound) {
  return v >= -bound && v <= bound;
}

inline bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline bool valid_name(std::string_view name) {
  return !name.empty() && std::none_of(name.begin(), name.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u <= ' ' || u == 0x7f;
  });
}

// CRC-32 (zlib's, the ISO-HDLC polynomial) of `bytes`.
std::uint32_t crc32_of(std::string_view bytes);

// Decodes a blob that declares format 2 (checksum first, then every bound).
Result<MotionRecording> decode_motion_v2(std::string_view bytes);

}  // namespace egoreach::db::detail
