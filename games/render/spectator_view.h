#pragma once
// A second view of the frame the headset shows, for the therapist: drawn with the same
// renderer and the same uploaded frame, right after the eyes (games/desktop's window).

#include "render/renderer.h"
#include "render/room.h"

namespace egoreach::render {

class SpectatorView {
 public:
  virtual ~SpectatorView() = default;
  // `renderer` holds this frame's upload; `room` says where the patient sits.
  virtual void show(Renderer& renderer, const RoomLayout& room) = 0;
};

}  // namespace egoreach::render
