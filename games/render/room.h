#pragma once
// The room the patient sits in: a floor, four walls and the chair under the patient, so
// that the space reads as a place and the seat is where the patient feels it. The chair is
// placed once from the body (under the hips, facing where the trunk faces) and stays.
// Units: metres; frame: world (the floor is y = 0).

#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "render/draw_list.h"

namespace egoreach::render {

struct RoomLayout {
  glm::vec3 seat_world_m{0.0f, 0.45f, 0.0f};  // the top of the seat, under the hips
  glm::vec3 facing_world{0.0f, 0.0f, 1.0f};   // horizontal, unit: where the seated patient faces
  float half_size_m = 3.0f;                   // the floor and walls around the seat
  float wall_height_m = 2.6f;
};

// The chair under the body in this pose: the seat top a hip joint's depth under the hips,
// facing the trunk's front. The floor stays at y = 0.
RoomLayout room_around(const BodyModel& body, const BodyState& state);

void append_room(const RoomLayout& room, DrawList& out);

}  // namespace egoreach::render
