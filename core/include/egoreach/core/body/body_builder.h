#pragma once
// Builds a body model for a skeleton, from a calibration or, by default, from the
// skeleton's own proportions and standard anthropometric ratios.

#include "egoreach/core/body/body_calibration.h"
#include "egoreach/core/body/body_model.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"

namespace egoreach {

// `pose` is the pose the calibration was measured in (for the world format: the rest pose
// of target_surface.csv, i.e. the character's first frame). Fails when the skeleton lacks
// a humanoid role the body needs, or when the calibration's joint is missing.
Result<BodyModel> build_body_from_calibration(const Skeleton& skeleton, const Pose& pose,
                                              const BodyCalibration& calibration);

// Landmarks placed from the skeleton's shoulder and hip widths in `pose` (any pose in which
// the trunk is upright enough to tell up from forward: a seated or standing frame).
Result<BodyModel> build_body_from_proportions(const Skeleton& skeleton, const Pose& pose);

}  // namespace egoreach
