// egoreach-cli export-motion --db PATH --trial ID --out FILE.bvh (SPEC section 8): a
// trial's recorded motion as BVH (db/motion_bvh_export.h: the recorded skeleton, in
// centimetres). The database is opened read-only; the file is written through a temporary
// file renamed into place, so a failure leaves nothing half done. Errors name the trial:
// no such trial, no recording, a damaged recording.

#include <charconv>
#include <cstdio>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "egoreach/db/motion_bvh_export.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/trials.h"

namespace egoreach::cli {

int run_export_motion_command(const std::vector<std::string>& raw) {
  const std::string cmd = "export-motion";
  const char* usage = "usage: egoreach-cli export-motion --db PATH --trial ID --out FILE.bvh";
  auto args = ArgumentList::parse(cmd, raw, {{"db", "trial", "out"}, {}});
  if (!args)
    return report_error(cmd, args.error() + " (" + usage + ")", 2);
  for (const char* required : {"db", "trial", "out"}) {
    if (!args.value().has(required))
      return report_error(cmd, std::string("missing option --") + required + " (" + usage + ")", 2);
  }
  const std::string key = *args.value().value("trial");
  std::int64_t trial = 0;
  const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), trial);
  if (ec != std::errc() || end != key.data() + key.size() || trial <= 0)
    return report_error(cmd, "--trial '" + key + "' is not a trial id (a positive integer)", 2);
  const std::string path = *args.value().value("db");
  const std::string out = *args.value().value("out");

  // A trial's recording is stored the same way at every schema version (an older motion
  // format is decoded as such), so an unmigrated database is read as it is.
  auto database = open_database_for_reading(cmd, path, SchemaAge::kAnyVersion);
  if (!database)
    return report_error(cmd, database.error());
  const std::string what = "trial " + std::to_string(trial) + " of " + path;
  auto blob = db::TrialRepository(database.value()).motion(db::Principal::local_operator(), trial);
  if (!blob) {
    // TrialRepository::motion ends its message so for an unknown trial.
    const std::string unknown = "no trial " + std::to_string(trial);
    if (blob.error().ends_with(unknown))
      return report_error(cmd, unknown + " in " + path);
    return report_error(cmd, blob.error());
  }
  if (!blob.value())
    return report_error(cmd, what + " has no motion recording");
  auto recording = db::decode_motion_recording(blob.value()->bytes);
  if (!recording)
    return report_error(cmd,
                        "the motion recording of " + what + " is damaged: " + recording.error());
  const db::MotionRecording& r = recording.value();
  if (r.frame_count() != blob.value()->frame_count ||
      r.joint_count() != blob.value()->joint_count) {
    return report_error(cmd, "the motion recording of " + what + " is damaged: it holds " +
                                 std::to_string(r.frame_count()) + " frames of " +
                                 std::to_string(r.joint_count()) + " joints, its row says " +
                                 std::to_string(blob.value()->frame_count) + " of " +
                                 std::to_string(blob.value()->joint_count));
  }
  const BvhMotion bvh = db::motion_to_bvh(r);
  if (Status s = write_bvh_file(out, bvh); !s)
    return report_error(cmd, s.error());
  std::printf("exported the motion of trial %lld: %d frames of %d joints%s at %.6g Hz to %s\n",
              static_cast<long long>(trial), r.frame_count(), r.joint_count(),
              r.skeleton_inferred ? " (skeleton inferred from the motion)" : "",
              1.0 / bvh.frame_time_s, out.c_str());
  return 0;
}

}  // namespace egoreach::cli
