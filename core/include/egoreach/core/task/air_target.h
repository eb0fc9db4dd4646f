#pragma once
// The thesis's air target (section 4.4.1): at distance d from both the first target T1 and
// the unused skin target T3, i.e. on the circle where the spheres of radius d around T1 and
// T3 intersect, at that circle's topmost point (highest along `up`). The circle's centre is
// the midpoint m of T1 T3, its radius r = sqrt(d^2 - (|T3 - T1| / 2)^2), its plane normal
// n = unit(T3 - T1); the topmost point is m + r unit(up - (up . n) n).
// Units: metres; frame: any (world in the games), shared by every input and the output.

#include <glm/vec3.hpp>

#include "egoreach/core/result.h"

namespace egoreach::task {

// Errors (a calibration problem to show, never a crash): d not positive, T1 and T3 at the
// same place, |T3 - T1| > 2 d (the spheres do not intersect: the targets are too far apart
// for this arm length), `up` zero or along T1 -> T3 (no single topmost point).
Result<glm::vec3> air_target_position(glm::vec3 t1_m, glm::vec3 t3_m, float distance_m,
                                      glm::vec3 up = {0.0f, 1.0f, 0.0f});

}  // namespace egoreach::task
