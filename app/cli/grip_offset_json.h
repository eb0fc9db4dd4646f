#pragma once
// A controller-to-wrist offset (tracking/grip_offset.h) as JSON, shared by `egoreach-cli
// track --calibrate-grips` and egoreach-play's calibration progress line: an object with
// "wrist_in_grip_m", "distal", "radial" and "palmar", each {"x", "y", "z"} in the grip's frame
// (metres, unit vectors).

#include <string_view>

#include <glm/vec3.hpp>

#include "cli/json_writer.h"
#include "egoreach/core/tracking/grip_offset.h"

namespace egoreach::cli {

void write_vector(JsonWriter& json, std::string_view key, glm::vec3 v);
void write_grip_offset(JsonWriter& json, std::string_view key, const tracking::GripOffset& offset);

}  // namespace egoreach::cli
