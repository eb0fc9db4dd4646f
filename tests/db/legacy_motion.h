#pragma once
// Format 1 of the motion recording as builds before schema version 6 wrote it (the
// encoder is gone from the product, which only reads the format): for tests of the
// decoder and of the migration that converts such recordings.
//   "EGMO" | u16 1 | u16 joints | u32 frames, then per frame f64 time and per joint
//   f32 x, y, z world position and i16 x, y, z, w world rotation (round(q * 32767), w >= 0)

#include <span>
#include <string>

#include "egoreach/db/motion_format.h"

namespace egoreach::db::testing {

std::string encode_legacy_motion(std::span<const MotionFrame> frames, std::uint16_t joints);

}  // namespace egoreach::db::testing
