#include "cli/grip_offset_json.h"

namespace egoreach::cli {

void write_vector(JsonWriter& json, std::string_view key, glm::vec3 v) {
  json.begin_object(key)
      .field("x", static_cast<double>(v.x))
      .field("y", static_cast<double>(v.y))
      .field("z", static_cast<double>(v.z))
      .end_object();
}

void write_grip_offset(JsonWriter& json, std::string_view key, const tracking::GripOffset& offset) {
  json.begin_object(key);
  write_vector(json, "wrist_in_grip_m", offset.wrist_in_grip_m);
  write_vector(json, "distal", offset.distal);
  write_vector(json, "radial", offset.radial);
  write_vector(json, "palmar", offset.palmar);
  json.end_object();
}

}  // namespace egoreach::cli
