#pragma once
// A trial's recorded motion as BVH (SPEC section 8, egoreach-cli export-motion): the
// recorded skeleton with its rest offsets, in centimetres (the usual unit of BVH tools;
// the recording is in metres); the root with position and rotation channels, every other
// joint with rotation channels (Z X Y, as the capture in ../shared/mocap), and position
// channels too on the joints whose local translation the recording stores. One BVH frame
// per recorded frame; the frame time is the recording's usual interval (the mean of the
// intervals near the median; 1/90 s for fewer than two frames): frames the recording ring
// dropped leave gaps that BVH, with its constant frame time, cannot show.

#include "egoreach/core/motion/bvh.h"
#include "egoreach/db/motion_format.h"

namespace egoreach::db {

inline constexpr double kBvhExportUnitToMetres = 0.01;  // centimetres

BvhMotion motion_to_bvh(const MotionRecording& recording);

}  // namespace egoreach::db
