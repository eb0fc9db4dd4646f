// MotionEncoder (motion_format.h): format 2, a chunk of frames at a time.
#include "egoreach/db/motion_format.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <vector>

#include <zstd.h>
#include <glm/geometric.hpp>

#include "byte_io.h"
#include "motion_format_v2.h"
#include "motion_hierarchy.h"

namespace egoreach::db {

using namespace detail;

namespace {

// The encoder's choices (the decoder reads the steps from the blob).
constexpr std::uint16_t kChunkFrames = 64;
// Translation step 2^-13 m = 0.12 mm: rounding each axis leaves at most sqrt(3)/2 steps.
constexpr std::uint8_t kTranslationExponent = 13;
// A joint keeps its rest offset while that puts it within this of its recorded position.
constexpr double kRestOffsetTolerance_m = 0.4e-3;
// Rotation steps: at most 2^-11 rad (error <= sqrt(3)/2 x 2^-11 rad = 0.024 degree), finer
// for a joint with long bones below it, so that its rotation error moves a child by at
// most kLeverError_m and children keep their rest offsets.
constexpr int kCoarsestRotationExponent = 11;
constexpr int kFinestRotationExponent = 20;
constexpr double kLeverError_m = 0.05e-3;

constexpr double kMaxTimeSpan_s = 4.0e9;  // under 2^52 us

// Residuals of `values` (n x 3) after `h`, written component-major: all x, all y, all z.
void append_residuals(std::string& out, std::span<const std::array<std::int64_t, 3>> values,
                      const History& h, bool linear) {
  for (int axis = 0; axis < 3; ++axis) {
    std::int64_t last = h.last[axis], before = h.before[axis];
    for (const auto& v : values) {
      put_varint(out, v[axis] - predict(last, before, linear));
      before = last;
      last = v[axis];
    }
  }
}

std::size_t residual_bytes(std::span<const std::array<std::int64_t, 3>> values, History h,
                           bool linear) {
  std::size_t bytes = 0;
  for (const auto& v : values) {
    for (int axis = 0; axis < 3; ++axis) {
      bytes += static_cast<std::size_t>(
          detail::varint_size(v[axis] - predict(h.last[axis], h.before[axis], linear)));
    }
    h.push(v);
  }
  return bytes;
}

bool usable(const JointSample& s) {
  const glm::quat& q = s.rotation_world;
  const float norm2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  return finite(s.position_world_m) && std::isfinite(norm2) && norm2 > 0.25f && norm2 < 4.0f &&
         glm::length(s.position_world_m) <= kMaxPosition_m;
}

std::string storable_name(const std::string& name, int joint) {
  std::string out = name.substr(0, 255);
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= ' ' || u == 0x7f)
      c = '_';
  }
  return out.empty() ? "joint" + std::to_string(joint) : out;
}

// Per joint, the step exponent of its rotation: the longest bone below it is its lever.
std::vector<int> rotation_exponents(const Skeleton& skeleton) {
  std::vector<double> lever_m(static_cast<std::size_t>(skeleton.joint_count()), 0.0);
  for (JointIndex c = 1; c < skeleton.joint_count(); ++c) {
    double& lever = lever_m[static_cast<std::size_t>(skeleton.parent(c))];
    lever = std::max(lever, static_cast<double>(glm::length(skeleton.rest_offset_m(c))));
  }
  std::vector<int> out;
  for (const double lever : lever_m) {
    int exponent = kCoarsestRotationExponent;
    while (exponent < kFinestRotationExponent &&
           std::sqrt(3.0) / 2.0 * step_of(exponent) * lever > kLeverError_m) {
      ++exponent;
    }
    out.push_back(exponent);
  }
  return out;
}

}  // namespace

struct MotionEncoder::State {
  std::uint16_t joints = 0;
  bool infer = false;
  Skeleton skeleton;  // given, or inferred when the first chunk is encoded
  std::vector<int> rotation_exponent;
  bool started = false;

  std::vector<double> chunk_times;
  std::vector<JointSample> chunk_samples;  // chunk frames x joints

  std::vector<History> rotation_history, translation_history;
  std::vector<glm::dvec3> last_vector;   // per joint, the last quantised rotation vector
  std::vector<JointSample> last_sample;  // per joint, the last usable input
  std::vector<bool> has_last_sample;
  double first_time_s = 0.0;
  double last_time_s = 0.0;
  std::int64_t last_us = 0, last_step_us = 0;
  std::uint32_t frames = 0;
  std::uint64_t replaced = 0;

  // The payload so far. Compressed once, by take(): zstd then sizes its tables to it (a
  // few seconds' trial needs far less than a 30-minute one).
  std::string payload;
  ZSTD_CCtx* zstd = nullptr;

  // Scratch for one chunk.
  std::vector<JointState> states;  // chunk frames x joints
  std::vector<std::array<std::int64_t, 3>> q_rotation, q_translation;
  std::vector<glm::dvec3> translations;

  void reset();
  void start();
  void encode_chunk();
  std::string compress() const;
};

void MotionEncoder::State::reset() {
  started = false;
  if (infer)
    skeleton = Skeleton();
  chunk_times.clear();
  chunk_samples.clear();
  frames = 0;
  replaced = 0;
  last_us = last_step_us = 0;
  payload.clear();
}

void MotionEncoder::State::start() {
  if (infer)
    skeleton = detail::infer_skeleton(chunk_samples, joints);
  assert(skeleton.joint_count() == joints);
  rotation_history.assign(joints, History{});
  translation_history.assign(joints, History{});
  last_vector.assign(joints, glm::dvec3(0.0));
  const double translation_step = step_of(kTranslationExponent);
  put<std::uint8_t>(payload, infer ? kSkeletonInferred : 0);
  put<std::uint8_t>(payload, kTranslationExponent);
  put<std::uint16_t>(payload, kChunkFrames);
  for (JointIndex j = 0; j < joints; ++j) {
    glm::vec3 rest = skeleton.rest_offset_m(j);
    if (!finite(rest) || glm::length(rest) > kMaxPosition_m)
      rest = glm::vec3(0.0f);
    skeleton.set_rest_offset_m(j, rest);
  }
  rotation_exponent = rotation_exponents(skeleton);
  for (JointIndex j = 0; j < joints; ++j) {
    const glm::vec3 rest = skeleton.rest_offset_m(j);
    const std::string name = storable_name(skeleton.name(j), j);
    put<std::uint16_t>(payload,
                       j == 0 ? kRootParent : static_cast<std::uint16_t>(skeleton.parent(j)));
    put<float>(payload, rest.x);
    put<float>(payload, rest.y);
    put<float>(payload, rest.z);
    put<std::uint8_t>(payload, static_cast<std::uint8_t>(rotation_exponent[j]));
    put<std::uint8_t>(payload, static_cast<std::uint8_t>(name.size()));
    payload += name;
    // A stored translation starts predicted from the rest offset.
    for (int axis = 0; axis < 3; ++axis) {
      translation_history[j].last[axis] =
          std::llround(static_cast<double>(rest[axis]) / translation_step);
    }
    translation_history[j].before = translation_history[j].last;
  }
  if (!chunk_times.empty())
    put<double>(payload, first_time_s);
  started = true;
}

void MotionEncoder::State::encode_chunk() {
  if (!started)
    start();
  const std::size_t n = chunk_times.size();
  const std::size_t jn = joints;
  for (const double t : chunk_times) {
    const std::int64_t us = std::llround((t - first_time_s) / kMicrosecond_s);
    const std::int64_t step = us - last_us;
    put_varint(payload, step - last_step_us);
    last_us = us;
    last_step_us = step;
  }
  states.resize(n * jn);
  q_rotation.resize(n);
  q_translation.resize(n);
  translations.resize(n);
  const double translation_step = step_of(kTranslationExponent);
  for (JointIndex j = 0; j < joints; ++j) {
    const JointIndex parent = skeleton.parent(j);
    const double rotation_step = step_of(rotation_exponent[j]);
    const glm::dvec3 rest(skeleton.rest_offset_m(j));
    // Rotations first: the joint's rotation relative to its decoded parent.
    glm::dvec3 near = last_vector[j];
    bool keep_rest = true;
    for (std::size_t f = 0; f < n; ++f) {
      const JointState p = parent == kNoJoint ? JointState{} : states[f * jn + parent];
      const JointSample& s = chunk_samples[f * jn + j];
      const glm::dquat local =
          glm::normalize(glm::conjugate(p.rotation) * glm::normalize(glm::dquat(s.rotation_world)));
      const glm::dvec3 v = detail::rotation_vector_near(local, near);
      auto& q = q_rotation[f];
      for (int axis = 0; axis < 3; ++axis)
        q[axis] = std::llround(v[axis] / rotation_step);
      near = glm::dvec3(static_cast<double>(q[0]), static_cast<double>(q[1]),
                        static_cast<double>(q[2])) *
             rotation_step;
      translations[f] =
          glm::conjugate(p.rotation) * (glm::dvec3(s.position_world_m) - p.position_m);
      keep_rest = keep_rest && glm::length(translations[f] - rest) <= kRestOffsetTolerance_m;
    }
    last_vector[j] = near;
    for (std::size_t f = 0; f < n; ++f) {
      const JointState p = parent == kNoJoint ? JointState{} : states[f * jn + parent];
      glm::dvec3 t = rest;
      if (!keep_rest) {
        auto& q = q_translation[f];
        for (int axis = 0; axis < 3; ++axis)
          q[axis] = std::llround(translations[f][axis] / translation_step);
        t = dequantise_translation(q, translation_step);
      }
      states[f * jn + j] = compose(p, dequantise_rotation(q_rotation[f], rotation_step), t);
    }
    const std::span<const std::array<std::int64_t, 3>> qr(q_rotation.data(), n);
    const std::span<const std::array<std::int64_t, 3>> qt(q_translation.data(), n);
    const bool rotation_linear = residual_bytes(qr, rotation_history[j], true) <
                                 residual_bytes(qr, rotation_history[j], false);
    const bool translation_linear =
        !keep_rest && residual_bytes(qt, translation_history[j], true) <
                          residual_bytes(qt, translation_history[j], false);
    put<std::uint8_t>(payload,
                      static_cast<std::uint8_t>((keep_rest ? 0 : kTranslationStored) |
                                                (rotation_linear ? kRotationLinear : 0) |
                                                (translation_linear ? kTranslationLinear : 0)));
    append_residuals(payload, qr, rotation_history[j], rotation_linear);
    for (const auto& q : qr)
      rotation_history[j].push(q);
    if (!keep_rest) {
      append_residuals(payload, qt, translation_history[j], translation_linear);
      for (const auto& q : qt)
        translation_history[j].push(q);
    }
  }
  chunk_times.clear();
  chunk_samples.clear();
}

std::string MotionEncoder::State::compress() const {
  std::string out(ZSTD_compressBound(payload.size()), '\0');
  const std::size_t n =
      ZSTD_compress2(zstd, out.data(), out.size(), payload.data(), payload.size());
  // Compressing into a buffer of the bound's size fails only for want of memory.
  assert(!ZSTD_isError(n));
  out.resize(ZSTD_isError(n) ? 0 : n);
  return out;
}

MotionEncoder::MotionEncoder(const Skeleton& skeleton) : state_(std::make_unique<State>()) {
  assert(skeleton.joint_count() >= 1 && skeleton.joint_count() <= 0xffff);
  state_->joints = static_cast<std::uint16_t>(skeleton.joint_count());
  state_->skeleton = skeleton;
  state_->zstd = ZSTD_createCCtx();
  // Level 9: on the real capture 5 % smaller than the default level 3 (level 19: 8 %, much
  // slower); the writer thread has time to spare (a second of 30 joints encodes in about
  // 1 ms).
  ZSTD_CCtx_setParameter(state_->zstd, ZSTD_c_compressionLevel, 9);
  state_->last_sample.resize(state_->joints);
  state_->has_last_sample.assign(state_->joints, false);
}

MotionEncoder::MotionEncoder(std::uint16_t joint_count)
    : MotionEncoder([&] {
        Skeleton placeholder;
        for (int j = 0; j < joint_count; ++j)
          placeholder.add_joint("joint" + std::to_string(j), j == 0 ? kNoJoint : 0, {});
        return placeholder;
      }()) {
  assert(joint_count >= 1);
  state_->infer = true;
}

MotionEncoder::~MotionEncoder() {
  ZSTD_freeCCtx(state_->zstd);
}

void MotionEncoder::add(double time_s, std::span<const JointSample> joints) {
  State& s = *state_;
  assert(joints.size() == s.joints);
  if (!std::isfinite(time_s)) {
    time_s = s.frames == 0 ? 0.0 : s.last_time_s;
    ++s.replaced;
  }
  if (s.frames == 0)
    s.first_time_s = time_s;
  if (std::abs(time_s - s.first_time_s) > kMaxTimeSpan_s) {
    time_s = s.last_time_s;
    ++s.replaced;
  }
  s.last_time_s = time_s;
  s.chunk_times.push_back(time_s);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (usable(joints[j])) {
      s.last_sample[j] = joints[j];
      s.has_last_sample[j] = true;
    } else {
      ++s.replaced;
      if (!s.has_last_sample[j])
        s.last_sample[j] = JointSample{};
    }
    s.chunk_samples.push_back(s.last_sample[j]);
  }
  ++s.frames;
  if (s.chunk_times.size() == kChunkFrames)
    s.encode_chunk();
}

std::uint32_t MotionEncoder::frame_count() const {
  return state_->frames;
}

std::uint16_t MotionEncoder::joint_count() const {
  return state_->joints;
}

std::uint64_t MotionEncoder::replaced_samples() const {
  return state_->replaced;
}

std::string MotionEncoder::take() {
  State& s = *state_;
  if (!s.started)
    s.start();
  if (!s.chunk_times.empty())
    s.encode_chunk();
  const std::string compressed = s.compress();
  std::string out;
  out.reserve(kHeaderBytes + compressed.size() + kTrailerBytes);
  out.append(kMagic, 4);
  put<std::uint16_t>(out, kMotionFormatVersion);
  put<std::uint16_t>(out, s.joints);
  put<std::uint32_t>(out, s.frames);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(s.payload.size()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(compressed.size()));
  out += compressed;
  const std::uint32_t crc = crc32_of(out);
  put<std::uint32_t>(out, crc);
  s.last_sample.assign(s.joints, JointSample{});
  s.has_last_sample.assign(s.joints, false);
  s.reset();
  return out;
}

}  // namespace egoreach::db
