#pragma once
// Format 1 of the motion recording, read only (recordings stored before schema version 6,
// and any the migration could not convert). Little-endian:
//   header  "EGMO" | u16 format version (1) | u16 joint count N | u32 frame count F
//   frame   f64 time (s) then N x { f32 x, y, z position (world, metres) |
//                                   i16 x, y, z, w rotation (world), q * 32767 }
// It has no checksum: only its size and header are checked.

#include <string_view>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/motion_format.h"

namespace egoreach::db::detail {

inline constexpr std::size_t kLegacyMotionHeaderBytes = 12;
inline constexpr std::size_t kLegacyMotionJointBytes = 20;

Result<std::vector<MotionFrame>> decode_legacy_motion(std::string_view bytes);

}  // namespace egoreach::db::detail
