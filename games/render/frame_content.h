#pragma once
// Everything one frame shows, gathered into a DrawList once and drawn from every camera
// (both eyes, the desktop or spectator view): the room and chair, the avatar in the
// displayed pose, the game's targets, the question panel with the button pointed at, and
// the controllers' pointing rays.
// Units: metres; frame: world.

#include <span>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/skeleton/pose.h"
#include "framework/scene.h"
#include "render/avatar_geometry.h"
#include "render/draw_list.h"
#include "render/panel.h"
#include "render/room.h"
#include "render/scene_geometry.h"

namespace egoreach::render {

struct FrameContent {
  const BodyModel* body = nullptr;         // the avatar's body model
  const BodyState* displayed = nullptr;    // its surface in the displayed pose
  std::span<const RigidTransform> avatar;  // its joints, world
  const games::Scene* scene = nullptr;     // may be null: no targets
  const RoomLayout* room = nullptr;        // may be null: no room
  const Panel* panel = nullptr;            // may be null: no question
  int highlighted_button = -1;
  std::span<const PointerRay> pointers;
};

// Clears `out` and fills it (reusing its capacity). Precondition: body and displayed set.
void build_draw_list(const AvatarGeometry& avatar, const FrameContent& content, DrawList& out);

}  // namespace egoreach::render
