// The decoder of format 2: the checksum first, then every bound.
#include "motion_format_v2.h"

#include <algorithm>
#include <cstring>
#include <new>
#include <numbers>
#include <string>
#include <vector>

#include <zlib.h>
#include <zstd.h>
#include <glm/geometric.hpp>

#include "byte_io.h"

namespace egoreach::db::detail {

namespace {

std::string motion_error_at(std::size_t offset, const std::string& what) {
  return "motion recording: payload byte " + std::to_string(offset) + ": " + what;
}

}  // namespace

std::uint32_t crc32_of(std::string_view bytes) {
  return static_cast<std::uint32_t>(
      crc32_z(0L, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

Result<MotionRecording> decode_motion_v2(std::string_view bytes) {
  ByteReader header(bytes);
  std::uint32_t magic = 0, frames = 0, payload_bytes = 0, compressed_bytes = 0;
  std::uint16_t version = 0, joints = 0;
  if (!header.get(magic) || !header.get(version) || !header.get(joints) || !header.get(frames) ||
      !header.get(payload_bytes) || !header.get(compressed_bytes) ||
      bytes.size() < kHeaderBytes + kTrailerBytes) {
    return make_error("motion recording: " + std::to_string(bytes.size()) +
                      " bytes, shorter than the 24-byte header and checksum of format 2");
  }
  const std::size_t expected = kHeaderBytes + std::size_t{compressed_bytes} + kTrailerBytes;
  if (bytes.size() != expected) {
    return make_error("motion recording: " + std::to_string(bytes.size()) + " bytes, expected " +
                      std::to_string(expected) + " from the compressed size at byte 16 (" +
                      (bytes.size() < expected ? "truncated" : "extended") + " or corrupt)");
  }
  std::uint32_t stored_crc = 0;
  std::memcpy(&stored_crc, bytes.data() + bytes.size() - kTrailerBytes, sizeof stored_crc);
  const std::uint32_t crc = crc32_of(bytes.substr(0, bytes.size() - kTrailerBytes));
  if (crc != stored_crc) {
    return make_error("motion recording: checksum mismatch (CRC-32 at byte " +
                      std::to_string(bytes.size() - kTrailerBytes) + "): the recording is damaged");
  }
  // From here on the bytes are as the encoder wrote them, unless the damage matched the
  // checksum: everything is still bounded.
  if (joints == 0)
    return make_error("motion recording: joint count 0 at byte 6");
  // Every joint of every frame takes at least 3 payload bytes (its rotation residuals).
  if (payload_bytes > kMaxPayloadBytes ||
      std::uint64_t{frames} * joints * 3 > std::uint64_t{payload_bytes}) {
    return make_error("motion recording: payload size " + std::to_string(payload_bytes) +
                      " at byte 12 does not fit " + std::to_string(frames) + " frames of " +
                      std::to_string(joints) + " joints");
  }
  std::string payload;
  try {
    payload.resize(payload_bytes);
  } catch (const std::bad_alloc&) {
    return make_error("motion recording: no memory for a payload of " +
                      std::to_string(payload_bytes) + " bytes");
  }
  const std::size_t got = ZSTD_decompress(payload.data(), payload.size(),
                                          bytes.data() + kHeaderBytes, compressed_bytes);
  if (ZSTD_isError(got)) {
    return make_error(std::string("motion recording: cannot decompress the payload: ") +
                      ZSTD_getErrorName(got));
  }
  if (got != payload_bytes) {
    return make_error("motion recording: payload is " + std::to_string(got) +
                      " bytes, the header at byte 12 says " + std::to_string(payload_bytes));
  }

  ByteReader in(payload);
  const auto fail = [&](const std::string& what) -> Result<MotionRecording> {
    return make_error(motion_error_at(in.offset(), what));
  };
  std::uint8_t flags = 0, translation_exponent = 0;
  std::uint16_t chunk_frames = 0;
  if (!in.get(flags) || !in.get(translation_exponent) || !in.get(chunk_frames))
    return fail("truncated settings");
  if ((flags & ~kSkeletonInferred) != 0)
    return fail("unknown flags " + std::to_string(flags));
  if (translation_exponent < kMinExponent || translation_exponent > kMaxTranslationExponent)
    return fail("translation step exponent " + std::to_string(translation_exponent));
  if (chunk_frames == 0)
    return fail("chunk of 0 frames");

  MotionRecording out;
  out.format_version = kMotionFormatVersion;
  out.skeleton_inferred = (flags & kSkeletonInferred) != 0;
  std::vector<int> rotation_exponent(joints);
  for (int j = 0; j < joints; ++j) {
    std::uint16_t parent = 0;
    float rest[3];
    std::uint8_t exponent = 0, name_length = 0;
    std::string_view name;
    if (!in.get(parent) || !in.get(rest[0]) || !in.get(rest[1]) || !in.get(rest[2]) ||
        !in.get(exponent) || !in.get(name_length) || !in.get_bytes(name_length, name)) {
      return fail("truncated skeleton at joint " + std::to_string(j));
    }
    if (j == 0 ? parent != kRootParent : parent >= j)
      return fail("joint " + std::to_string(j) + " has parent " + std::to_string(parent));
    const glm::vec3 offset(rest[0], rest[1], rest[2]);
    if (!finite(offset) || glm::length(offset) > kMaxPosition_m)
      return fail("joint " + std::to_string(j) + " has a rest offset out of range");
    if (exponent < kMinExponent || exponent > kMaxRotationExponent)
      return fail("joint " + std::to_string(j) + " rotation step exponent " +
                  std::to_string(exponent));
    if (!valid_name(name))
      return fail("joint " + std::to_string(j) + " has an empty name or one with blanks");
    rotation_exponent[static_cast<std::size_t>(j)] = exponent;
    out.skeleton.add_joint(std::string(name), j == 0 ? kNoJoint : parent, offset);
  }
  double first_time_s = 0.0;
  if (frames > 0 && (!in.get(first_time_s) || !std::isfinite(first_time_s)))
    return fail("missing or non-finite time of frame 0");

  const std::size_t jn = joints;
  try {
    out.times_s.resize(frames);
    out.local.resize(std::size_t{frames} * jn);
    out.world.resize(std::size_t{frames} * jn);
  } catch (const std::bad_alloc&) {
    return make_error("motion recording: no memory for " + std::to_string(frames) + " frames of " +
                      std::to_string(joints) + " joints");
  }
  out.translated.assign(jn, false);
  const double translation_step = step_of(translation_exponent);
  const std::int64_t max_translation_q =
      static_cast<std::int64_t>(std::ldexp(4.0 * kMaxPosition_m, translation_exponent));
  std::vector<History> rotation_history(jn), translation_history(jn);
  for (std::size_t j = 0; j < jn; ++j) {
    const glm::vec3 rest = out.skeleton.rest_offset_m(static_cast<JointIndex>(j));
    for (int axis = 0; axis < 3; ++axis)
      translation_history[j].last[axis] =
          std::llround(static_cast<double>(rest[axis]) / translation_step);
    translation_history[j].before = translation_history[j].last;
  }
  std::vector<JointState> states;
  std::vector<std::array<std::int64_t, 3>> q_rotation, q_translation;
  std::int64_t last_us = 0, last_step_us = 0;

  // Reads n x 3 residuals (component-major) into `values` under a predictor.
  const auto read_stream = [&](std::vector<std::array<std::int64_t, 3>>& values, std::size_t n,
                               const History& history, bool linear, std::int64_t bound) {
    values.resize(n);
    for (int axis = 0; axis < 3; ++axis) {
      std::int64_t last = history.last[axis], before = history.before[axis];
      for (std::size_t f = 0; f < n; ++f) {
        std::int64_t r = 0;
        if (!in.get_varint(r) || !within(r, 4 * bound))
          return false;
        const std::int64_t v = predict(last, before, linear) + r;
        if (!within(v, bound))
          return false;
        values[f][axis] = v;
        before = last;
        last = v;
      }
    }
    return true;
  };

  for (std::size_t start = 0; start < frames; start += chunk_frames) {
    const std::size_t n = std::min<std::size_t>(chunk_frames, frames - start);
    for (std::size_t f = 0; f < n; ++f) {
      std::int64_t r = 0;
      if (!in.get_varint(r) || !within(r, 2 * kMaxMicroseconds))
        return fail("bad time residual of frame " + std::to_string(start + f));
      const std::int64_t step = last_step_us + r;
      const std::int64_t us = last_us + step;
      if (!within(step, 2 * kMaxMicroseconds) || !within(us, kMaxMicroseconds))
        return fail("time of frame " + std::to_string(start + f) + " out of range");
      out.times_s[start + f] = first_time_s + static_cast<double>(us) * kMicrosecond_s;
      last_us = us;
      last_step_us = step;
    }
    states.resize(n * jn);
    for (std::size_t j = 0; j < jn; ++j) {
      const auto joint = static_cast<JointIndex>(j);
      std::uint8_t joint_flags = 0;
      if (!in.get(joint_flags) || (joint_flags & ~kKnownJointFlags) != 0) {
        return fail("bad flags of joint " + std::to_string(j) + " in the chunk at frame " +
                    std::to_string(start));
      }
      const bool stored = (joint_flags & kTranslationStored) != 0;
      if (!stored && (joint_flags & kTranslationLinear) != 0)
        return fail("predictor flag without translations, joint " + std::to_string(j));
      const double rotation_step = step_of(rotation_exponent[j]);
      const auto max_rotation_q =
          static_cast<std::int64_t>(std::ceil(2.0 * std::numbers::pi / rotation_step)) + 1;
      if (!read_stream(q_rotation, n, rotation_history[j], (joint_flags & kRotationLinear) != 0,
                       max_rotation_q)) {
        return fail("bad rotation of joint " + std::to_string(j) + " in the chunk at frame " +
                    std::to_string(start));
      }
      for (std::size_t f = 0; f < n; ++f)
        rotation_history[j].push(q_rotation[f]);
      if (stored) {
        if (!read_stream(q_translation, n, translation_history[j],
                         (joint_flags & kTranslationLinear) != 0, max_translation_q)) {
          return fail("bad translation of joint " + std::to_string(j) + " in the chunk at frame " +
                      std::to_string(start));
        }
        for (std::size_t f = 0; f < n; ++f)
          translation_history[j].push(q_translation[f]);
        out.translated[j] = true;
      }
      const JointIndex parent = out.skeleton.parent(joint);
      const glm::dvec3 rest(out.skeleton.rest_offset_m(joint));
      for (std::size_t f = 0; f < n; ++f) {
        const JointState p = parent == kNoJoint ? JointState{} : states[f * jn + parent];
        const glm::dquat local_rotation = dequantise_rotation(q_rotation[f], rotation_step);
        const glm::dvec3 t =
            stored ? dequantise_translation(q_translation[f], translation_step) : rest;
        const JointState s = compose(p, local_rotation, t);
        states[f * jn + j] = s;
        const std::size_t at = (start + f) * jn + j;
        out.local[at] = {glm::quat(local_rotation), glm::vec3(t)};
        out.world[at] = {glm::vec3(s.position_m), glm::quat(s.rotation)};
      }
    }
  }
  if (in.remaining() != 0)
    return fail(std::to_string(in.remaining()) + " bytes after the last frame");
  return out;
}

}  // namespace egoreach::db::detail
