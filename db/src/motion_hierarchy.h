#pragma once
// A skeleton for world-frame joint samples recorded without one (format 1 recordings, and
// writers given only a joint count). Joint 0 is the root; every other joint hangs from
// the earlier joint relative to which it moves least (its offset in that joint's frame
// varies least over the frames given), with that offset in the first frame as its rest
// offset. For a rigid skeleton this finds a parent of every joint with a constant
// offset, so the encoder stores rotations only; a joint that moves freely still round
// trips (the encoder stores its translations). Names are "joint<i>". Metres.

#include <span>

#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/db/motion_format.h"

namespace egoreach::db::detail {

// `frames_world` holds frame_count x joint_count samples, frame-major; joint_count >= 1.
// With no frames, every joint hangs from joint 0 at a zero offset.
Skeleton infer_skeleton(std::span<const JointSample> frames_world, int joint_count);

}  // namespace egoreach::db::detail
