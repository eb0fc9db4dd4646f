#include "render/room.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/palette.h"

namespace egoreach::render {

RoomLayout room_around(const BodyModel& body, const BodyState& state) {
  const auto pos = [&](HumanoidJoint j) { return state.humanoid_pos_world_m[static_cast<int>(j)]; };
  RoomLayout room;
  const glm::vec3 hips = pos(HumanoidJoint::kHips);
  const glm::vec3 up = glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 right = pos(HumanoidJoint::kRightUpperArm) - pos(HumanoidJoint::kLeftUpperArm);
  glm::vec3 forward = glm::cross(up, right);
  forward.y = 0.0f;
  room.facing_world =
      glm::length(forward) > 1e-4f ? glm::normalize(forward) : glm::vec3(0.0f, 0.0f, 1.0f);
  // The hip joints sit about a thigh's radius above the seat.
  float thigh_radius_m = 0.08f;
  for (const LimbCapsule& c : body.capsules) {
    if (c.role == HumanoidJoint::kLeftUpperLeg || c.role == HumanoidJoint::kRightUpperLeg)
      thigh_radius_m = c.radius_m;
  }
  const float seat_y = std::max(0.2f, pos(HumanoidJoint::kLeftUpperLeg).y - thigh_radius_m);
  room.seat_world_m = {hips.x, seat_y, hips.z};
  return room;
}

void append_room(const RoomLayout& room, DrawList& out) {
  const glm::quat none(1.0f, 0.0f, 0.0f, 0.0f);
  const glm::vec3 c(room.seat_world_m.x, 0.0f, room.seat_world_m.z);
  const float h = room.half_size_m;
  out.add_box(c - glm::vec3(0.0f, 0.01f, 0.0f), none, {h, 0.01f, h}, palette::kFloor);
  const float wall = room.wall_height_m;
  for (const glm::vec3 side : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0)})
    out.add_box(c + side * (h + 0.05f) + glm::vec3(0, 0.5f * wall, 0), none,
                {0.05f, 0.5f * wall, h}, palette::kWall);
  for (const glm::vec3 side : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)})
    out.add_box(c + side * (h + 0.05f) + glm::vec3(0, 0.5f * wall, 0), none,
                {h, 0.5f * wall, 0.05f}, palette::kWall);

  // The chair: a seat 44 cm square, four legs, a back behind the patient.
  const glm::vec3 f = room.facing_world;
  const glm::quat turn = glm::angleAxis(std::atan2(f.x, f.z), glm::vec3(0.0f, 1.0f, 0.0f));
  const glm::vec3 right = turn * glm::vec3(-1.0f, 0.0f, 0.0f);
  const float half_seat = 0.22f, board = 0.02f;
  // The seat's centre a little ahead of the hip joints: the thighs rest on it.
  const glm::vec3 seat = room.seat_world_m + f * 0.08f - glm::vec3(0.0f, board, 0.0f);
  out.add_box(seat, turn, {half_seat, board, half_seat}, palette::kChair);
  for (const float across : {-1.0f, 1.0f}) {
    for (const float along : {-1.0f, 1.0f}) {
      const glm::vec3 top = seat + right * (across * (half_seat - 0.02f)) +
                            f * (along * (half_seat - 0.02f)) - glm::vec3(0.0f, board, 0.0f);
      out.add_box({top.x, 0.5f * top.y, top.z}, turn, {0.02f, 0.5f * top.y, 0.02f},
                  palette::kChair);
    }
  }
  const glm::vec3 back = seat - f * (half_seat + 0.02f) + glm::vec3(0.0f, 0.25f, 0.0f);
  out.add_box(back, turn, {half_seat, 0.25f, 0.02f}, palette::kChair);
}

}  // namespace egoreach::render
