#pragma once
// Euler angles in the BVH convention. For a joint whose rotation channels are listed
// A B C, its local rotation is R = R_A(a) * R_B(b) * R_C(c) (column vectors, rotations
// about the joint's own parent-frame axes, angles in degrees as in the file).
// Joints may have 1, 2 or 3 distinct rotation axes in any order.

#include <span>

#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/motion/bvh_channel.h"

namespace egoreach {

// `rotation_channels` holds only rotation channels, each axis at most once;
// `degrees` one angle per channel.
glm::dquat dquat_from_bvh_euler(std::span<const BvhChannel> rotation_channels,
                                std::span<const double> degrees);
glm::quat quat_from_bvh_euler(std::span<const BvhChannel> rotation_channels,
                              std::span<const double> degrees);

// Decomposes `rotation` onto `rotation_channels` (same constraints as above) and writes
// the angles, in degrees, to `degrees`. Among the equivalent solutions it returns the one
// nearest, angle by angle modulo 360, to `previous_degrees`, so animation curves keep no
// 360-degree jumps; at gimbal lock (middle angle +-90) the first angle keeps its previous
// value. With fewer than three axes a rotation that is not representable is projected:
// on one axis its twist about that axis is kept (swing-twist decomposition); on two axes
// A B, b is the middle angle of its A B C decomposition (C the missing axis) and a the
// twist about A of R * R_B(b)^-1.
void bvh_euler_from_quat(std::span<const BvhChannel> rotation_channels, glm::dquat rotation,
                         std::span<const double> previous_degrees, std::span<double> degrees);

}  // namespace egoreach
