#include "render/frame_content.h"

#include <cassert>

namespace egoreach::render {

void build_draw_list(const AvatarGeometry& avatar, const FrameContent& content, DrawList& out) {
  assert(content.body != nullptr && content.displayed != nullptr);
  out.clear();
  if (content.room != nullptr)
    append_room(*content.room, out);
  avatar.append(*content.body, *content.displayed, content.avatar, out);
  if (content.scene != nullptr)
    append_targets(*content.scene, out);
  if (content.panel != nullptr)
    content.panel->append(out, content.highlighted_button);
  for (const PointerRay& ray : content.pointers)
    append_pointer(ray, out);
}

}  // namespace egoreach::render
