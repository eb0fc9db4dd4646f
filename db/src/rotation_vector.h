#pragma once
// Rotation vectors (axis x angle, radians) of unit quaternions, in double precision: the
// quantised form of a recorded rotation. The map from vector to rotation is 1-Lipschitz
// (its differential has singular values 1 and sin(a/2)/(a/2) <= 1), so a vector off by
// e radians (Euclidean) gives a rotation off by at most e radians.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace egoreach::db::detail {

// The rotation vector of unit `q` with angle in [0, pi].
glm::dvec3 rotation_vector(const glm::dquat& q);

// A rotation by angle a about u is also the rotation by 2 pi - a about -u: of its vectors
// v (|v| <= pi) and v - 2 pi v/|v|, the one nearer `near`, so that the vectors of
// consecutive frames stay close when the angle crosses pi.
glm::dvec3 rotation_vector_near(const glm::dquat& q, const glm::dvec3& near);

// The unit quaternion of rotation vector `v` (any length).
glm::dquat rotation_from_vector(const glm::dvec3& v);

}  // namespace egoreach::db::detail
