#pragma once
// Options shared by the motion commands (distort, retarget, track): the distortion, the
// effectors, the units of the input files, the body of a skeleton, the output file.

#include <array>
#include <string>
#include <vector>

#include "cli/argument_list.h"
#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/distortion/distortion.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/pipeline/motion_pipeline.h"

namespace egoreach::cli {

// --gain-db G | --function exponential|cosine --strength S --action-range M. `warnings`
// receives advice for the user (a backward-moving cosine strength).
Result<Distortion> distortion_from_options(const ArgumentList& args, bool gain_required,
                                           std::vector<std::string>& warnings);
// --effectors LeftHand,RightHand,... (case-insensitive; "hands", "feet", "all"); both
// hands by default.
Result<std::array<bool, kEffectorCount>> effectors_from_options(const ArgumentList& args);
// --proximity-exponent K (0.25 to 8) into `k`, which keeps its value when the option is absent.
Status proximity_exponent_from_options(const ArgumentList& args, float& k);
// --units auto|cm|m.
Result<BvhReadOptions> bvh_options(const ArgumentList& args);
// The body of `motion`'s skeleton: from the calibration file when given, otherwise from
// the skeleton's proportions, both in the motion's first frame.
Result<BodyModel> load_body(const BvhMotion& motion,
                            const std::optional<std::string>& calibration_path);

std::string describe_distortion(const Distortion& distortion);

// Everything distort and retarget read the same way: the distortion, the effectors,
// --proximity-exponent and --units, with the warnings to show the user.
struct MotionCommandSetup {
  PipelineSettings settings;
  BvhReadOptions read_options;
  std::vector<std::string> warnings;
};
Result<MotionCommandSetup> motion_setup_from_options(const ArgumentList& args, bool gain_required);

// Refuses an --out that is one of the command's input files (--in, --target, --body),
// through any path or link: an output must never replace what it is computed from.
Status check_output_is_not_an_input(const ArgumentList& args, const std::string& out_path);

}  // namespace egoreach::cli
