#pragma once
// The one conversion from a file-unit offset to the in-memory metre offset, shared by the
// reader (to build the skeleton) and the writer (to tell an untouched offset, whose
// original file text can be written back, from an edited one).

#include <glm/vec3.hpp>

namespace egoreach::bvh_detail {

inline glm::vec3 file_units_to_metres(const glm::dvec3& file_units, double file_unit_to_m) {
  return glm::vec3(file_units * file_unit_to_m);
}

inline float file_value_to_metres(double file_value, double file_unit_to_m) {
  return static_cast<float>(file_value * file_unit_to_m);
}

}  // namespace egoreach::bvh_detail
