// egoreach-cli distort: encodes the effectors of every frame egocentrically on the body
// of the input, distorts, decodes on the same body, solves IK and writes a BVH file with
// the input's hierarchy, channels, rotation orders, units, frame count and frame time.

#include <cstdio>

#include "cli/commands/commands.h"
#include "cli/commands/motion_options.h"
#include "cli/json_writer.h"
#include "egoreach/core/pipeline/motion_pipeline.h"

namespace egoreach::cli {
namespace {

// A frame whose real effector is within this gap of the body counts as a self-contact in
// the summary (the hand's own capsule surface against the body's surface).
constexpr float kContactGapM = 0.01f;

int fail(const std::string& message) {
  std::fprintf(stderr, "egoreach-cli distort: %s\n", message.c_str());
  return 1;
}

}  // namespace

int run_distort_command(const std::vector<std::string>& raw_args) {
  const OptionSpec spec{{"in", "out", "gain-db", "function", "strength", "action-range", "body",
                         "effectors", "proximity-exponent", "units"},
                        {}};
  auto parsed = ArgumentList::parse("distort", raw_args, spec);
  if (!parsed)
    return fail(parsed.error());
  const ArgumentList& args = parsed.value();
  if (!args.positional().empty())
    return fail("unexpected argument '" + args.positional()[0] + "'");
  const auto in_path = args.value("in");
  const auto out_path = args.value("out");
  if (!in_path || !out_path)
    return fail("--in IN.bvh and --out OUT.bvh are required");
  if (Status s = check_output_is_not_an_input(args, *out_path); !s)
    return fail(s.error());

  auto setup = motion_setup_from_options(args, true);
  if (!setup)
    return fail(setup.error());
  const PipelineSettings& settings = setup.value().settings;
  const std::vector<std::string>& warnings = setup.value().warnings;
  for (const std::string& warning : warnings) {
    std::fprintf(stderr, "egoreach-cli distort: warning: %s\n", warning.c_str());
  }

  auto motion_result = read_bvh_file(*in_path, setup.value().read_options);
  if (!motion_result)
    return fail(motion_result.error());
  BvhMotion motion = std::move(motion_result).value();
  auto body = load_body(motion, args.value("body"));
  if (!body)
    return fail(*in_path + ": " + body.error());

  MotionPipeline pipeline(motion.skeleton, body.value(), settings);
  Pose tracked = motion.pose_at(0);
  Pose avatar = tracked;
  struct Totals {
    int unreached = 0, contacts = 0;
    double shift_sum_m = 0.0, max_shift_m = 0.0;
  };
  std::array<Totals, kEffectorCount> totals{};
  for (int frame = 0; frame < motion.frame_count; ++frame) {
    motion.pose_at(frame, tracked);
    const FrameReport& report = pipeline.run(tracked, frame * motion.frame_time_s, avatar);
    motion.set_pose(frame, avatar);
    for (int e = 0; e < kEffectorCount; ++e) {
      const EffectorReport& r = report.effectors[e];
      if (!r.distorted)
        continue;
      const double shift = glm::distance(r.real_goal_world_m, r.avatar_goal_world_m);
      totals[e].unreached += r.reached ? 0 : 1;
      totals[e].contacts += r.nearest_gap_m < kContactGapM ? 1 : 0;
      totals[e].shift_sum_m += shift;
      totals[e].max_shift_m = std::max(totals[e].max_shift_m, shift);
    }
  }
  if (Status written = write_bvh_file(*out_path, motion); !written)
    return fail(written.error());

  JsonWriter json;
  json.begin_object()
      .field("command", "distort")
      .field("in", *in_path)
      .field("out", *out_path)
      .field("frames", motion.frame_count)
      .field("frame_time_s", motion.frame_time_s)
      .field("distortion", describe_distortion(settings.distortion))
      .field("gain_db", settings.distortion.kind == DistortionKind::kLinearGain
                            ? settings.distortion.gain_db
                            : 0.0)
      .field("body", args.value("body").value_or("proportions"))
      .field("proximity_exponent", static_cast<double>(settings.egocentric.proximity_exponent))
      .field("contact_gap_m", static_cast<double>(kContactGapM));
  json.begin_object("effectors");
  for (int e = 0; e < kEffectorCount; ++e) {
    if (!settings.distorted[e])
      continue;
    json.begin_object(effector_name(kAllEffectors[e]))
        .field("unreached_frames", totals[e].unreached)
        .field("contact_frames", totals[e].contacts)
        .field("mean_shift_m",
               motion.frame_count ? totals[e].shift_sum_m / motion.frame_count : 0.0)
        .field("max_shift_m", totals[e].max_shift_m)
        .end_object();
  }
  json.end_object();
  json.begin_array("warnings");
  for (const std::string& warning : warnings)
    json.element(warning);
  json.end_array().end_object();
  std::printf("%s\n", json.str().c_str());
  return 0;
}

}  // namespace egoreach::cli
