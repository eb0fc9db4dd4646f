#include "egoreach/core/body/body_calibration.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "egoreach/core/io/excerpt.h"
#include "egoreach/core/io/input_bounds.h"
#include "egoreach/core/io/text_file.h"

namespace egoreach {
namespace {

constexpr TextLimits kCalibrationTextLimits{kBodyCalibrationMaxFileBytes,
                                            kBodyCalibrationMaxLineBytes, "a body calibration"};

std::string where(std::string_view source, int line) {
  return std::string(source) + ":" + std::to_string(line);
}

Result<std::vector<double>> parse_numbers(std::string_view line, std::string_view source,
                                          int line_number) {
  std::vector<double> numbers;
  std::size_t pos = 0;
  while (pos < line.size()) {
    while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t' || line[pos] == '\r'))
      ++pos;
    if (pos >= line.size())
      break;
    std::size_t end = line.find(',', pos);
    if (end == std::string_view::npos)
      end = line.size();
    std::string_view field = line.substr(pos, end - pos);
    while (!field.empty() &&
           (field.back() == ' ' || field.back() == '\t' || field.back() == '\r')) {
      field.remove_suffix(1);
    }
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || ec != std::errc() || ptr != field.data() + field.size() ||
        !std::isfinite(value)) {
      return make_error(where(source, line_number) + ": " + excerpt(field) +
                        " is not a finite number");
    }
    if (std::abs(value) > kBodyCalibrationMaxAbsValue) {
      return make_error(where(source, line_number) + ": " + excerpt(field) +
                        " is beyond 1e5 (1 km in centimetres)");
    }
    numbers.push_back(value);
    pos = end + 1;
  }
  return numbers;
}

bool within_coordinate_bound(const glm::dvec3& position_m) {
  return std::abs(position_m.x) <= kMaxInputCoordinateM &&
         std::abs(position_m.y) <= kMaxInputCoordinateM &&
         std::abs(position_m.z) <= kMaxInputCoordinateM;
}

}  // namespace

Result<BodyCalibration> parse_body_calibration(std::string_view text, std::string_view source,
                                               LengthUnit unit) {
  if (Status s = check_text_limits(text, source, kCalibrationTextLimits); !s)
    return Error{s.error()};
  std::vector<std::vector<double>> rows;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos)
      end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    ++line_number;
    pos = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) {
      if (end == text.size())
        break;
      return make_error(where(source, line_number) + ": empty line inside the calibration");
    }
    if (rows.size() == kLandmarkCount + 1) {
      return make_error(where(source, line_number) + ": expected " +
                        std::to_string(kLandmarkCount) +
                        " landmark lines and an optional hips line, found more");
    }
    auto numbers = parse_numbers(line, source, line_number);
    if (!numbers)
      return Error{numbers.error()};
    rows.push_back(std::move(numbers).value());
  }
  if (rows.size() < kLandmarkCount) {
    return make_error(where(source, line_number) + ": expected " + std::to_string(kLandmarkCount) +
                      " landmark lines (optionally a hips line), the file ends after " +
                      std::to_string(rows.size()));
  }

  BodyCalibration calibration;
  const bool joint_relative = rows[0].size() == 16;
  calibration.format =
      joint_relative ? BodyCalibration::Format::kJointRelative : BodyCalibration::Format::kWorld;
  const std::size_t point_width = joint_relative ? 16 : 3;
  if (joint_relative && rows.size() != kLandmarkCount) {
    return make_error(where(source, kLandmarkCount + 1) +
                      ": a joint-relative calibration has no hips line");
  }

  double largest = 0.0;
  for (const auto& row : rows) {
    for (double v : row)
      largest = std::max(largest, std::abs(v));
  }
  double to_m = 1.0;
  if (unit == LengthUnit::kCentimetres || (unit == LengthUnit::kAuto && largest > 3.0))
    to_m = 0.01;

  for (int i = 0; i < kLandmarkCount; ++i) {
    const Landmark& landmark = landmarks()[i];
    const auto& row = rows[i];
    const int line = i + 1;
    if (landmark.kind == LandmarkKind::kLimbRadius) {
      if (row.size() != 1) {
        return make_error(where(source, line) + ": " + std::string(landmark.name) +
                          " is a limb radius: expected 1 number, found " +
                          std::to_string(row.size()));
      }
      const double radius_m = row[0] * to_m;
      if (!(radius_m >= kBodyCalibrationMinRadiusM && radius_m <= kBodyCalibrationMaxRadiusM)) {
        return make_error(where(source, line) + ": radius of " + std::string(landmark.name) +
                          " must be from 1 mm to 1 m");
      }
      calibration.radii_m[i] = static_cast<float>(row[0] * to_m);
      continue;
    }
    if (row.size() != point_width) {
      return make_error(where(source, line) + ": " + std::string(landmark.name) +
                        " is a surface point: expected " + std::to_string(point_width) +
                        " numbers, found " + std::to_string(row.size()));
    }
    // Joint-relative lines are row-major 4x4 transforms: the translation is the last column.
    const glm::dvec3 position =
        joint_relative ? glm::dvec3(row[3], row[7], row[11]) : glm::dvec3(row[0], row[1], row[2]);
    if (!within_coordinate_bound(position * to_m)) {
      return make_error(where(source, line) + ": " + std::string(landmark.name) +
                        " is beyond 1 km");
    }
    calibration.positions_m[i] = glm::vec3(position * to_m);
  }
  if (rows.size() == kLandmarkCount + 1) {
    const auto& row = rows.back();
    if (row.size() != 3) {
      return make_error(where(source, kLandmarkCount + 1) +
                        ": the hips line needs 3 numbers, found " + std::to_string(row.size()));
    }
    const glm::dvec3 hips_m = glm::dvec3(row[0], row[1], row[2]) * to_m;
    if (!within_coordinate_bound(hips_m))
      return make_error(where(source, kLandmarkCount + 1) + ": the hips position is beyond 1 km");
    calibration.hips_position_m = glm::vec3(hips_m);
  }
  return calibration;
}

Result<BodyCalibration> read_body_calibration_file(const std::string& path, LengthUnit unit) {
  auto text = read_text_file(path, kCalibrationTextLimits);
  if (!text)
    return Error{text.error()};
  return parse_body_calibration(text.value(), path, unit);
}

}  // namespace egoreach
