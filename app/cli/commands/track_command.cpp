// egoreach-cli track: derives from a recording what a headset would report (the head pose,
// both controllers' grip and aim poses, the named trackers), rebuilds the seated upper body
// from those alone with the games' solver, writes the reconstruction with the input's
// hierarchy, channels, units, frame count and frame time, and prints the per-joint position
// errors against the input as JSON. --grip-offset has the recorded patient hold both
// controllers off the default (grip_offset.h); --calibrate-grips measures each hand's offset
// from the calibration's two grip movements performed from the first frame, solves with it,
// and adds a "grips" object: per hand the measured offset, the held one and their
// differences. Without these options the output is as it always was.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <system_error>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "cli/commands/commands.h"
#include "cli/commands/motion_options.h"
#include "cli/grip_offset_json.h"
#include "cli/json_writer.h"
#include "egoreach/core/io/excerpt.h"
#include "egoreach/core/task/self_contact.h"
#include "egoreach/core/tracking/grip_offset.h"
#include "egoreach/core/tracking/headset_replay.h"

namespace egoreach::cli {
namespace {

using tracking::ArmJoint;
using tracking::TrackerRole;

// SPEC section 9: the upper body from head and controllers.
struct Target {
  ArmJoint joint;
  double mean_m;
  double p95_m;  // 0: none
};
constexpr Target kTargets[] = {{ArmJoint::kWrist, 0.01, 0.0},
                               {ArmJoint::kShoulder, 0.03, 0.0},
                               {ArmJoint::kElbow, 0.05, 0.08}};

int fail(const std::string& message) {
  std::fprintf(stderr, "egoreach-cli track: %s\n", message.c_str());
  return 1;
}

// --trackers elbows,chest,waist (also left_elbow, right_elbow; none by default).
Result<std::array<bool, tracking::kTrackerRoleCount>> trackers_from_options(
    const ArgumentList& args) {
  std::array<bool, tracking::kTrackerRoleCount> worn{};
  const auto list = args.value("trackers");
  if (!list)
    return worn;
  std::stringstream stream(*list);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item == "elbows") {
      worn[static_cast<int>(TrackerRole::kLeftElbow)] = true;
      worn[static_cast<int>(TrackerRole::kRightElbow)] = true;
      continue;
    }
    bool found = false;
    for (int role = 0; role < tracking::kTrackerRoleCount; ++role) {
      if (item == tracking::tracker_role_name(static_cast<TrackerRole>(role)))
        worn[role] = found = true;
    }
    if (!found) {
      return make_error("--trackers: unknown tracker " + excerpt(item) +
                        " (elbows, left_elbow, right_elbow, chest, waist)");
    }
  }
  return worn;
}

double angle_deg(glm::vec3 a, glm::vec3 b) {
  return glm::degrees(std::acos(std::clamp(static_cast<double>(glm::dot(a, b)), -1.0, 1.0)));
}

// The "grips" object of --calibrate-grips.
void write_grips(JsonWriter& json, const tracking::ReplayResult& result) {
  json.begin_object("grips");
  for (const int side : {tracking::kLeft, tracking::kRight}) {
    const tracking::GripOffset& measured = (*result.measured_grips)[side];
    const tracking::GripOffset& held = result.held_grips[side];
    json.begin_object(side == tracking::kLeft ? "LeftHand" : "RightHand");
    write_grip_offset(json, "measured", measured);
    write_grip_offset(json, "held", held);
    json.field("wrist_error_m",
               static_cast<double>(glm::distance(measured.wrist_in_grip_m, held.wrist_in_grip_m)))
        .field("distal_error_deg", angle_deg(measured.distal, held.distal))
        .field("palmar_error_deg", angle_deg(measured.palmar, held.palmar));
    json.end_object();
  }
  json.end_object();
}

void write_stats(JsonWriter& json, const tracking::ErrorStats& stats) {
  json.field("mean_m", stats.mean_m)
      .field("median_m", stats.median_m)
      .field("p95_m", stats.p95_m)
      .field("max_m", stats.max_m);
}

}  // namespace

int run_track_command(const std::vector<std::string>& raw_args) {
  const OptionSpec spec{{"in", "out", "trackers", "body", "units", "grip-offset"},
                        {"calibrate-grips"}};
  auto parsed = ArgumentList::parse("track", raw_args, spec);
  if (!parsed)
    return fail(parsed.error());
  const ArgumentList& args = parsed.value();
  if (!args.positional().empty())
    return fail("unexpected argument '" + args.positional()[0] + "'");
  const auto in_path = args.value("in");
  const auto out_path = args.value("out");
  if (!in_path || !out_path)
    return fail("--in IN.bvh and --out OUT.bvh are required");
  // The reconstruction must never replace the recording it is measured against.
  if (Status s = check_output_is_not_an_input(args, *out_path); !s)
    return fail(s.error());
  auto trackers = trackers_from_options(args);
  if (!trackers)
    return fail(trackers.error());
  tracking::GripHold held;
  if (const auto text = args.value("grip-offset")) {
    auto parsed_hold = tracking::parse_grip_hold(*text);
    if (!parsed_hold)
      return fail("--grip-offset: " + parsed_hold.error());
    held = parsed_hold.value();
  }
  auto read_options = bvh_options(args);
  if (!read_options)
    return fail(read_options.error());

  auto motion_result = read_bvh_file(*in_path, read_options.value());
  if (!motion_result)
    return fail(motion_result.error());
  BvhMotion motion = std::move(motion_result).value();
  auto body = load_body(motion, args.value("body"));
  if (!body)
    return fail(*in_path + ": " + body.error());

  tracking::ReplayOptions options;
  options.headset.trackers = trackers.value();
  options.body = &body.value();
  options.held = held;
  options.measure_grips = args.has("calibrate-grips");
  // The output keeps the input's layout: each frame's values are replaced in place.
  auto replay = tracking::replay_through_headset(
      motion, options, [&motion](int frame, const Pose& pose) { motion.set_pose(frame, pose); });
  if (!replay)
    return fail(*in_path + ": " + replay.error());
  if (Status written = write_bvh_file(*out_path, motion); !written)
    return fail(written.error());
  const tracking::ReplayResult& result = replay.value();

  JsonWriter json;
  json.begin_object()
      .field("command", "track")
      .field("in", *in_path)
      .field("out", *out_path)
      .field("frames", motion.frame_count)
      .field("frame_time_s", motion.frame_time_s)
      .field("body", args.value("body").value_or("proportions"))
      .field("calibration_frame", 0)
      .field("lag_frames", result.accuracy.lag_frames);
  json.begin_array("trackers");
  for (int role = 0; role < tracking::kTrackerRoleCount; ++role) {
    if (options.headset.trackers[role])
      json.element(tracking::tracker_role_name(static_cast<TrackerRole>(role)));
  }
  json.end_array();
  json.begin_object("joints");
  for (JointIndex j = 0; j < motion.skeleton.joint_count(); ++j) {
    json.begin_object(motion.skeleton.name(j));
    write_stats(json, result.accuracy.joints[j]);
    json.end_object();
  }
  json.end_object();
  json.begin_object("targets");
  for (const Target& target : kTargets) {
    const tracking::ErrorStats& stats = result.arm_joints[static_cast<int>(target.joint)];
    json.begin_object(tracking::arm_joint_name(target.joint));
    write_stats(json, stats);
    json.field("target_mean_m", target.mean_m);
    if (target.p95_m > 0.0)
      json.field("target_p95_m", target.p95_m);
    json.field("met", stats.mean_m <= target.mean_m &&
                          (target.p95_m <= 0.0 || stats.p95_m <= target.p95_m));
    json.end_object();
  }
  json.end_object();
  json.field("contact_gap_m", static_cast<double>(task::kSelfContactGapM));
  json.begin_object("contacts");
  for (const int side : {tracking::kLeft, tracking::kRight}) {
    const tracking::ContactAgreement& c = result.contacts[side];
    json.begin_object(side == tracking::kLeft ? "LeftHand" : "RightHand")
        .field("recorded_frames", c.recorded_frames)
        .field("reconstructed_frames", c.reconstructed_frames)
        .field("kept_frames", c.kept_frames)
        .field("unreached_frames", result.unreached_frames[side])
        .end_object();
  }
  json.end_object();
  if (args.value("grip-offset")) {
    json.begin_object("grip_offset")
        .field("depth_m", static_cast<double>(held.depth_m))
        .field("lateral_m", static_cast<double>(held.lateral_m))
        .field("roll_deg", glm::degrees(static_cast<double>(held.roll_rad)))
        .field("pitch_deg", glm::degrees(static_cast<double>(held.pitch_rad)))
        .field("yaw_deg", glm::degrees(static_cast<double>(held.yaw_rad)))
        .end_object();
  }
  if (result.measured_grips)
    write_grips(json, result);
  json.end_object();
  std::printf("%s\n", json.str().c_str());
  return 0;
}

}  // namespace egoreach::cli
