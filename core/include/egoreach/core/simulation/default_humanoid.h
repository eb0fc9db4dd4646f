#pragma once
// A default humanoid for the synthetic simulated patient and for tests: the canonical joint
// set (humanoid.h) with Drillis & Contini's segment proportions of the standing height, and
// a seated posture (the thesis task is performed seated).
// Frame: Y up, the body faces +Z, so the patient's left is +X (the BVH convention). Metres.

#include "egoreach/core/simulation/body_dimensions.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach::simulation {

// Rest pose: standing, arms hanging at the sides. Every joint has its canonical name.
// Precondition: height_m > 0.
Skeleton make_default_humanoid(float height_m = 1.70f);

// The same humanoid with a patient's measured shoulder width, upper arm and forearm (the
// rest in the proportions of the stature). Precondition: check_body_dimensions(body) holds.
Skeleton make_humanoid(const BodyDimensions& body);

// Seated on a chair of knee height: hips and knees bent 90 degrees (thighs forward, shins
// down), feet on the floor (y = 0), trunk upright, arms hanging. For make_default_humanoid's
// skeleton.
Pose make_seated_pose(const Skeleton& skeleton);

}  // namespace egoreach::simulation
