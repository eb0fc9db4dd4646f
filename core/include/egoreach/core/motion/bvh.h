#pragma once
// BVH motion files: reading, writing and converting frames to and from poses.
//
// In memory the skeleton is in metres (world frame right-handed, Y up, as in BVH); the
// frame values keep the file's own units (length unit for positions, degrees for
// rotations) and layout, so a file read and written back keeps its units, channel
// layout, rotation orders and, for every value nobody changed, its exact numbers.
// Any channel layout is accepted: 0 to 6 distinct channels per joint in any order,
// position channels on any joint, any rotation order, fewer than three rotation axes.
// Reading is bounded (the limits below): whatever the input, the reader refuses it, naming
// the file and line, before it holds more than about the file plus 8 bytes per value.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/motion/bvh_channel.h"
#include "egoreach/core/motion/euler_angles.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach {

// kAuto takes the file to be in centimetres when the rest skeleton (joints and end
// sites, offsets summed from the root) spans more than kBvhAutoCentimetreExtent units
// along its largest bounding-box axis, in metres otherwise: a human is under 3 m tall
// or wide, and over 3 cm. The largest axis rather than Y keeps Z-up and lying rigs right.
enum class LengthUnit { kAuto, kCentimetres, kMetres };
inline constexpr double kBvhAutoCentimetreExtent = 3.0;

// What the reader accepts. A value beyond these is refused with its file and line.
// 512 MiB holds 30 minutes at 120 Hz of the 30-joint, 6-channel fixture rig (350 MB).
inline constexpr std::size_t kBvhMaxFileBytes = std::size_t{512} << 20;
inline constexpr std::size_t kBvhMaxLineBytes = std::size_t{1} << 20;  // a frame of 6144 channels
inline constexpr int kBvhMaxJoints = 1024;                             // End Sites not counted
inline constexpr std::size_t kBvhMaxNameBytes = 256;
inline constexpr int kBvhMaxFrames = 1'000'000;                     // 2.3 h at 120 Hz
inline constexpr std::size_t kBvhMaxValues = std::size_t{1} << 26;  // frames x channels
// Frame Time, seconds: 10 kHz to one frame every 10 s.
inline constexpr double kBvhMinFrameTimeS = 1e-4;
inline constexpr double kBvhMaxFrameTimeS = 10.0;
// |rotation channel|, degrees: unwrapped curves of real recordings stay far below.
inline constexpr double kBvhMaxRotationDeg = 1e6;
// OFFSETs and position channels, converted to metres: |value| <= kMaxInputCoordinateM
// (io/input_bounds.h, 1 km).

struct BvhReadOptions {
  LengthUnit unit = LengthUnit::kAuto;
};

struct BvhMotion {
  Skeleton skeleton;                              // rest offsets and end sites in METRES
  std::vector<std::vector<BvhChannel>> channels;  // per joint, file order
  std::vector<int> first_channel;                 // per joint: index of its first value in a frame
  int channels_per_frame = 0;
  int frame_count = 0;
  double frame_time_s = 0.0;
  double file_unit_to_m = 1.0;  // 0.01 when the file is in centimetres
  std::vector<double> values;   // frame-major raw values, FILE units / degrees

  // The OFFSETs as the file wrote them (file units), per joint and per end site, so that
  // writing reproduces them exactly. format_bvh uses one only while the skeleton's metre
  // offset still equals its conversion; empty (e.g. a motion built in code) is allowed.
  std::vector<glm::dvec3> rest_offsets_file_units;
  std::vector<std::optional<glm::dvec3>> end_sites_file_units;

  // Local pose of a frame, in metres / quaternions (translation channels replace the
  // rest offset for the joints that have them; missing channels keep the rest value).
  Pose pose_at(int frame) const;
  // Same, without allocating: `pose` already sized for the skeleton.
  void pose_at(int frame, Pose& pose) const;
  // Writes `pose` into frame `frame`'s channel values in the file's own layout, order and
  // units. For each joint whose local rotation changed (quaternion distance > 1e-7),
  // Euler angles in that joint's channel order are recomputed, choosing among equivalent
  // solutions the one nearest (per angle, modulo 360) to the frame's previous values so
  // curves have no 360-degree jumps; unchanged joints keep their exact original values.
  // A position component is rewritten only when it differs from what pose_at gives.
  // What the layout cannot hold is lost: translations of joints without position
  // channels, and rotations off the axes of joints with fewer than 3 rotation channels
  // (projected, see bvh_euler_from_quat).
  void set_pose(int frame, const Pose& pose);

  // The values of one frame (channels_per_frame of them).
  std::span<const double> frame_values(int frame) const;
  std::span<double> frame_values(int frame);
};

// Errors name the source and the line: "<source_name>:<line>: <what>", quoting at most a
// short excerpt of the input (io/excerpt.h).
Result<BvhMotion> parse_bvh(std::string_view text, std::string_view source_name,
                            const BvhReadOptions& = {});
Result<BvhMotion> read_bvh_file(const std::string& path, const BvhReadOptions& = {});

// Same hierarchy, channels, order and units; joints written depth-first (the order a
// parsed file has). Numbers use the shortest representation that reads back to the same
// double, so parse_bvh(format_bvh(m)) reproduces every value exactly.
// `motion` must be consistent (see check_bvh_motion).
std::string format_bvh(const BvhMotion& motion);
// Writes through AtomicReplacement (io/atomic_file.h): never a half-written file; a link is
// followed, a device or a folder refused, an existing file's mode kept, a new file 0600.
Status write_bvh_file(const std::string& path, const BvhMotion& motion);

// Sizes of channels, first_channel and values agree with the skeleton and frame count;
// channels are distinct per joint; frame time positive and finite; every value and
// offset finite (the error names the first frame, joint and channel that is not), so
// that no file is ever written with a NaN or an infinity.
Status check_bvh_motion(const BvhMotion& motion);

}  // namespace egoreach
