#pragma once
// The binary motion recording of a trial (motion_recordings.data; the layout, the
// quantisation steps and why they meet the tolerances are in docs/database.md).
//
// Format 2, written by MotionEncoder: the recorded skeleton (names, parents, rest offsets
// in metres) and, per frame, every joint's local rotation as a quantised rotation vector
// and, where the skeleton's rest offset does not reproduce the joint's position, its
// quantised local translation; integers predicted from the previous frames, the residuals
// zstd-compressed; a CRC-32 over the whole blob. Quantisation is closed-loop: each joint is
// quantised relative to its parent as the decoder will reconstruct it, so errors never
// add up along a chain. Every joint's world position is within kMotionPositionTolerance_m
// and its world rotation within kMotionRotationTolerance_rad of the frames given, times
// within kMotionTimeTolerance_s.
// Format 1 (world positions as f32, rotations as i16 components, no skeleton) is still
// read: recordings stored before schema version 6, and any the migration could not
// convert.
//
// Decoding checks the blob's size, version and checksum before anything else and bounds
// every count and length: a damaged blob is an error naming what and where, never
// garbage.

#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach::db {

inline constexpr std::uint16_t kMotionFormatVersion = 2;  // what MotionEncoder writes
inline constexpr std::uint16_t kLegacyMotionFormatVersion = 1;

// What the encoder guarantees, for every joint of every frame, in the world frame.
inline constexpr double kMotionPositionTolerance_m = 0.5e-3;
inline constexpr double kMotionRotationTolerance_rad = 0.05 * std::numbers::pi / 180.0;
inline constexpr double kMotionTimeTolerance_s = 1e-6;

struct JointSample {
  glm::vec3 position_world_m{0.0f};
  glm::quat rotation_world{1.0f, 0.0f, 0.0f, 0.0f};  // unit quaternion
};

struct MotionFrame {
  double time_s = 0.0;
  std::vector<JointSample> joints;
};

// A decoded recording.
struct MotionRecording {
  std::uint16_t format_version = kMotionFormatVersion;
  // The recorded skeleton (metres). Recordings made without one (format 1, or a writer
  // given only a joint count) get one inferred from the motion: joint0, joint1, ...
  Skeleton skeleton;
  bool skeleton_inferred = false;
  std::vector<double> times_s;  // per frame, the session clock
  // frame_count x joint_count, frame-major: each joint relative to its parent (the local
  // pose; forward kinematics of it gives `world`) and in the world frame.
  std::vector<RigidTransform> local;
  std::vector<JointSample> world;
  // Per joint: whether its local translation is stored (differs from the rest offset in
  // some frame) rather than always the rest offset.
  std::vector<bool> translated;

  int frame_count() const { return static_cast<int>(times_s.size()); }
  int joint_count() const { return skeleton.joint_count(); }
  std::span<const JointSample> world_frame(int frame) const;
  std::span<const RigidTransform> local_frame(int frame) const;
};

// The largest error of `decoded` against `original` (same frame and joint counts); a
// value that is not finite on either side counts as an infinite error.
struct MotionError {
  double position_m = 0.0;
  double rotation_rad = 0.0;
  double time_s = 0.0;
  bool within_tolerance() const {
    return position_m <= kMotionPositionTolerance_m &&
           rotation_rad <= kMotionRotationTolerance_rad && time_s <= kMotionTimeTolerance_s;
  }
};
Result<MotionError> motion_error(std::span<const MotionFrame> original,
                                 const MotionRecording& decoded);

// Encodes frames as they come: each chunk of 64 frames is quantised and predicted when it
// fills; take() does the last one and compresses the whole (zstd then sizes its tables to
// the recording).
class MotionEncoder {
 public:
  // Records `skeleton`'s joints (1 to 65535 of them). Names are stored as given, with
  // blanks and control characters replaced by '_' and cut to 255 bytes.
  explicit MotionEncoder(const Skeleton& skeleton);
  // Records joint_count (>= 1) joints of an unknown skeleton: one is inferred from the
  // first chunk of frames.
  explicit MotionEncoder(std::uint16_t joint_count);
  ~MotionEncoder();
  MotionEncoder(const MotionEncoder&) = delete;
  MotionEncoder& operator=(const MotionEncoder&) = delete;

  // `joints` has joint_count() world-frame samples. A non-finite value (or a translation
  // over 1 km) is replaced by the joint's previous one, and counted.
  void add(double time_s, std::span<const JointSample> joints);
  std::uint32_t frame_count() const;
  std::uint16_t joint_count() const;
  std::uint64_t replaced_samples() const;
  // The encoded recording; the encoder starts a new, empty one afterwards (same skeleton,
  // or a new inference).
  std::string take();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The format version a blob declares (bytes 4-5), when it starts with the magic.
std::optional<std::uint16_t> motion_format_version(std::string_view bytes);

// Decodes a recording of either format.
Result<MotionRecording> decode_motion_recording(std::string_view bytes);
// The same, as world-frame samples per frame.
Result<std::vector<MotionFrame>> decode_motion(std::string_view bytes);

}  // namespace egoreach::db
