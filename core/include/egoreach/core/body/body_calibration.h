#pragma once
// A body calibration: measured surface landmarks and limb radii, as read from the two
// CSV formats of ../shared/mocap/README.md:
//  - joint-relative (source_surface.csv): a mesh point is a 4x4 row-major transform
//    relative to the joint it is attached to; a limb line is a capsule radius;
//  - world (target_surface.csv): a mesh point is a position in the character's rest
//    pose; a limb line is a radius; an optional 32nd line is the hips position in that
//    pose, so that the landmarks can be aligned with the skeleton's own hips.
// Lines are in landmark order (surface_landmarks.h). Lengths are converted to metres:
// a file whose values exceed 3 in magnitude is in centimetres (no body part is 3 m from
// its joint), unless the unit is forced.
// Bounds (refused with the file and line): at most 64 KiB and lines of at most 4 KiB;
// every number finite and within 1e5 in magnitude; positions within 1 km
// (kMaxInputCoordinateM) and radii from 1 mm to 1 m once converted.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "egoreach/core/body/surface_landmarks.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/result.h"

namespace egoreach {

inline constexpr std::size_t kBodyCalibrationMaxFileBytes = 64 * 1024;
inline constexpr std::size_t kBodyCalibrationMaxLineBytes = 4 * 1024;
inline constexpr double kBodyCalibrationMaxAbsValue = 1e5;  // 1 km in centimetres
inline constexpr double kBodyCalibrationMinRadiusM = 0.001;
inline constexpr double kBodyCalibrationMaxRadiusM = 1.0;

struct BodyCalibration {
  enum class Format { kJointRelative, kWorld };
  Format format = Format::kWorld;
  // Per landmark: a joint-relative offset (kJointRelative) or a rest-pose world position
  // (kWorld), metres; unused for limb-radius landmarks.
  std::array<glm::vec3, kLandmarkCount> positions_m{};
  std::array<float, kLandmarkCount> radii_m{};  // limb-radius landmarks only
  std::optional<glm::vec3> hips_position_m;     // kWorld only
};

Result<BodyCalibration> parse_body_calibration(std::string_view text, std::string_view source_name,
                                               LengthUnit unit = LengthUnit::kAuto);
Result<BodyCalibration> read_body_calibration_file(const std::string& path,
                                                   LengthUnit unit = LengthUnit::kAuto);

}  // namespace egoreach
