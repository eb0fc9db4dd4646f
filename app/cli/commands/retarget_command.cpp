// egoreach-cli retarget: the source animation decoded egocentrically on another character
// (its first frame is its rest pose), optionally distorted; writes the target's hierarchy,
// channels, rotation orders and units with the source's frame count and frame time.

#include <cstdio>

#include "cli/commands/commands.h"
#include "cli/commands/motion_options.h"
#include "cli/json_writer.h"
#include "egoreach/core/retarget/retargeter.h"

namespace egoreach::cli {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "egoreach-cli retarget: %s\n", message.c_str());
  return 1;
}

}  // namespace

int run_retarget_command(const std::vector<std::string>& raw_args) {
  const OptionSpec spec{{"in", "target", "out", "gain-db", "function", "strength", "action-range",
                         "source-body", "target-body", "effectors", "proximity-exponent", "units"},
                        {}};
  auto parsed = ArgumentList::parse("retarget", raw_args, spec);
  if (!parsed)
    return fail(parsed.error());
  const ArgumentList& args = parsed.value();
  if (!args.positional().empty())
    return fail("unexpected argument '" + args.positional()[0] + "'");
  const auto in_path = args.value("in");
  const auto target_path = args.value("target");
  const auto out_path = args.value("out");
  if (!in_path || !target_path || !out_path) {
    return fail("--in IN.bvh, --target TARGET.bvh and --out OUT.bvh are required");
  }
  if (Status s = check_output_is_not_an_input(args, *out_path); !s)
    return fail(s.error());
  auto setup = motion_setup_from_options(args, false);
  if (!setup)
    return fail(setup.error());
  const PipelineSettings& settings = setup.value().settings;
  const std::vector<std::string>& warnings = setup.value().warnings;
  for (const std::string& warning : warnings) {
    std::fprintf(stderr, "egoreach-cli retarget: warning: %s\n", warning.c_str());
  }

  auto source_result = read_bvh_file(*in_path, setup.value().read_options);
  if (!source_result)
    return fail(source_result.error());
  const BvhMotion source = std::move(source_result).value();
  auto target_result = read_bvh_file(*target_path, setup.value().read_options);
  if (!target_result)
    return fail(target_result.error());
  BvhMotion target = std::move(target_result).value();
  if (target.frame_count < 1)
    return fail(*target_path + ": the target needs a rest frame");

  auto source_body = load_body(source, args.value("source-body"));
  if (!source_body)
    return fail(*in_path + ": " + source_body.error());
  auto target_body = load_body(target, args.value("target-body"));
  if (!target_body)
    return fail(*target_path + ": " + target_body.error());

  // The output: the target's layout, its rest frame repeated, then every frame rewritten.
  const Pose target_rest = target.pose_at(0);
  const std::vector<double> rest_values(target.values.begin(),
                                        target.values.begin() + target.channels_per_frame);
  target.frame_count = source.frame_count;
  target.frame_time_s = source.frame_time_s;
  target.values.clear();
  for (int f = 0; f < source.frame_count; ++f) {
    target.values.insert(target.values.end(), rest_values.begin(), rest_values.end());
  }

  Retargeter retargeter(source.skeleton, source_body.value(), target.skeleton, target_body.value(),
                        target_rest, settings);
  Pose source_pose = source.pose_at(0);
  Pose target_pose = target_rest;
  std::array<int, kEffectorCount> unreached{};
  for (int frame = 0; frame < source.frame_count; ++frame) {
    source.pose_at(frame, source_pose);
    const FrameReport& report = retargeter.run(source_pose, target_pose);
    target.set_pose(frame, target_pose);
    for (int e = 0; e < kEffectorCount; ++e) {
      if (report.effectors[e].distorted && !report.effectors[e].reached)
        ++unreached[e];
    }
  }
  if (Status written = write_bvh_file(*out_path, target); !written)
    return fail(written.error());

  JsonWriter json;
  json.begin_object()
      .field("command", "retarget")
      .field("in", *in_path)
      .field("target", *target_path)
      .field("out", *out_path)
      .field("frames", target.frame_count)
      .field("frame_time_s", target.frame_time_s)
      .field("distortion", describe_distortion(settings.distortion))
      .field("source_body", args.value("source-body").value_or("proportions"))
      .field("target_body", args.value("target-body").value_or("proportions"));
  json.begin_object("effectors");
  for (int e = 0; e < kEffectorCount; ++e) {
    if (!settings.distorted[e])
      continue;
    json.begin_object(effector_name(kAllEffectors[e]))
        .field("unreached_frames", unreached[e])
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
