#include "egoreach/db/motion_format.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>

#include "motion_format_v1.h"
#include "motion_format_v2.h"

namespace egoreach::db {

std::span<const JointSample> MotionRecording::world_frame(int frame) const {
  const auto n = static_cast<std::size_t>(joint_count());
  return std::span<const JointSample>(world).subspan(static_cast<std::size_t>(frame) * n, n);
}

std::span<const RigidTransform> MotionRecording::local_frame(int frame) const {
  const auto n = static_cast<std::size_t>(joint_count());
  return std::span<const RigidTransform>(local).subspan(static_cast<std::size_t>(frame) * n, n);
}

std::optional<std::uint16_t> motion_format_version(std::string_view bytes) {
  if (bytes.size() < 6 || bytes.compare(0, 4, std::string_view(detail::kMagic, 4)) != 0)
    return std::nullopt;
  std::uint16_t version = 0;
  std::memcpy(&version, bytes.data() + 4, sizeof version);
  return version;
}

Result<MotionRecording> decode_motion_recording(std::string_view bytes) {
  const std::optional<std::uint16_t> version = motion_format_version(bytes);
  if (!version) {
    return make_error(bytes.size() < 6 ? "motion recording: " + std::to_string(bytes.size()) +
                                             " bytes, shorter than a header"
                                       : "motion recording: bad magic at byte 0 (expected EGMO)");
  }
  if (*version == kMotionFormatVersion)
    return detail::decode_motion_v2(bytes);
  if (*version == kLegacyMotionFormatVersion) {
    // No skeleton in format 1: re-encoding infers one (exactly as the migration does).
    auto frames = detail::decode_legacy_motion(bytes);
    if (!frames)
      return make_error(frames.error());
    std::uint16_t joints = 0;
    std::memcpy(&joints, bytes.data() + 6, sizeof joints);
    MotionEncoder encoder(joints);
    for (const MotionFrame& f : frames.value())
      encoder.add(f.time_s, f.joints);
    auto decoded = detail::decode_motion_v2(encoder.take());
    if (decoded)
      decoded.value().format_version = kLegacyMotionFormatVersion;
    return decoded;
  }
  return make_error("motion recording: format version " + std::to_string(*version) +
                    " at byte 4 is not supported (this build reads 1 and 2)");
}

Result<std::vector<MotionFrame>> decode_motion(std::string_view bytes) {
  if (motion_format_version(bytes) == kLegacyMotionFormatVersion)
    return detail::decode_legacy_motion(bytes);
  auto recording = decode_motion_recording(bytes);
  if (!recording)
    return make_error(recording.error());
  const MotionRecording& r = recording.value();
  std::vector<MotionFrame> out(static_cast<std::size_t>(r.frame_count()));
  for (int f = 0; f < r.frame_count(); ++f) {
    out[static_cast<std::size_t>(f)].time_s = r.times_s[static_cast<std::size_t>(f)];
    const auto frame = r.world_frame(f);
    out[static_cast<std::size_t>(f)].joints.assign(frame.begin(), frame.end());
  }
  return out;
}

namespace {

// The larger error; a value that is not finite (an original NaN) counts as infinite.
double worse(double so_far, double error) {
  return std::isfinite(error) ? std::max(so_far, error) : std::numeric_limits<double>::infinity();
}

}  // namespace

Result<MotionError> motion_error(std::span<const MotionFrame> original,
                                 const MotionRecording& decoded) {
  if (static_cast<int>(original.size()) != decoded.frame_count())
    return make_error("motion recording: " + std::to_string(decoded.frame_count()) +
                      " frames decoded, " + std::to_string(original.size()) + " expected");
  MotionError e;
  for (std::size_t f = 0; f < original.size(); ++f) {
    const auto frame = decoded.world_frame(static_cast<int>(f));
    if (original[f].joints.size() != frame.size())
      return make_error("motion recording: frame " + std::to_string(f) + " has " +
                        std::to_string(frame.size()) + " joints decoded, " +
                        std::to_string(original[f].joints.size()) + " expected");
    e.time_s = worse(e.time_s, std::abs(original[f].time_s - decoded.times_s[f]));
    for (std::size_t j = 0; j < frame.size(); ++j) {
      const JointSample& a = original[f].joints[j];
      const JointSample& b = frame[j];
      e.position_m = worse(e.position_m, glm::length(glm::dvec3(a.position_world_m) -
                                                     glm::dvec3(b.position_world_m)));
      glm::dquat qa = glm::normalize(glm::dquat(a.rotation_world));
      glm::dquat qb = glm::normalize(glm::dquat(b.rotation_world));
      if (glm::dot(qa, qb) < 0.0)
        qb = -qb;
      // |a - b| = 2 sin(angle / 4) and |a + b| = 2 cos(angle / 4): accurate at small angles,
      // where acos of the dot product is not.
      const double chord =
          glm::length(glm::dvec4(qa.x - qb.x, qa.y - qb.y, qa.z - qb.z, qa.w - qb.w));
      const double sum =
          glm::length(glm::dvec4(qa.x + qb.x, qa.y + qb.y, qa.z + qb.z, qa.w + qb.w));
      e.rotation_rad = worse(e.rotation_rad, 4.0 * std::atan2(chord, sum));
    }
  }
  return e;
}

}  // namespace egoreach::db
