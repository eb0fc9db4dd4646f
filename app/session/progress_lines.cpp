#include "session/progress_lines.h"

#include <optional>
#include <string>

#include "cli/grip_offset_json.h"
#include "cli/json_writer.h"

namespace egoreach::session {
namespace {

void put(std::FILE* out, const cli::JsonWriter& line) {
  std::fprintf(out, "%s\n", line.str().c_str());
  std::fflush(out);
}

// A JSON number is a double: exact for every id below 2^53.
double id_number(std::int64_t id) {
  return static_cast<double>(id);
}

void optional_field(cli::JsonWriter& line, std::string_view key, std::optional<double> value) {
  if (value)
    line.field(key, *value);
}

}  // namespace

void print_session_line(std::FILE* out, std::int64_t session_id, std::string_view game, int trials,
                        const calibration::GainDecision& gain) {
  cli::JsonWriter line;
  line.begin_object()
      .field("event", "session")
      .field("session", id_number(session_id))
      .field("game", game)
      .field("trials", trials)
      .field("gain_db", gain.gain_db)
      .field("policy", gain.policy)
      .field("reason", gain.reason)
      .end_object();
  put(out, line);
}

void print_target_line(std::FILE* out, std::int64_t session_id, int trial,
                       const games::SceneTarget& target) {
  cli::JsonWriter line;
  line.begin_object()
      .field("event", "target")
      .field("session", id_number(session_id))
      .field("trial", trial)
      .field("target", target.name)
      .field("x_m", static_cast<double>(target.position_world_m.x))
      .field("y_m", static_cast<double>(target.position_world_m.y))
      .field("z_m", static_cast<double>(target.position_world_m.z))
      .end_object();
  put(out, line);
}

void print_trial_line(std::FILE* out, int trials, int committed, const db::TrialRecord& trial) {
  cli::JsonWriter line;
  line.begin_object()
      .field("event", "trial")
      .field("session", id_number(trial.session_id))
      .field("trial", trial.trial_index + 1)
      .field("trials", trials)
      .field("committed", committed)
      .field("success", trial.success)
      .field("gain_db", trial.gain_db);
  optional_field(line, "movement_time_s", trial.movement_time_s);
  optional_field(line, "peak_speed_m_s", trial.peak_speed_m_s);
  optional_field(line, "path_length_ratio", trial.path_length_ratio);
  optional_field(line, "sparc", trial.sparc);
  line.end_object();
  put(out, line);
}

void print_end_line(std::FILE* out, std::int64_t session_id, std::string_view status,
                    int committed) {
  cli::JsonWriter line;
  line.begin_object()
      .field("event", "end")
      .field("session", id_number(session_id))
      .field("status", status)
      .field("committed", committed)
      .end_object();
  put(out, line);
}

void print_calibration_line(std::FILE* out, std::int64_t session_id, int attempts,
                            const tracking::HeadsetCalibration& calibration) {
  const tracking::BodyProportions& p = calibration.proportions;
  cli::JsonWriter line;
  line.begin_object()
      .field("event", "calibration")
      .field("session", id_number(session_id))
      .field("status", "calibrated")
      .field("attempts", attempts)
      .field("eye_height_m", static_cast<double>(p.eye_height_m))
      .field("stature_m", static_cast<double>(p.stature_m))
      .field("shoulder_width_m", static_cast<double>(p.shoulder_width_m))
      .field("upper_arm_m", static_cast<double>(p.upper_arm_m))
      .field("forearm_m", static_cast<double>(p.forearm_m))
      .begin_object("grips");
  cli::write_grip_offset(line, "left", calibration.grips[tracking::kLeft]);
  cli::write_grip_offset(line, "right", calibration.grips[tracking::kRight]);
  line.end_object().end_object();
  put(out, line);
}

void print_calibration_failed_line(std::FILE* out, std::int64_t session_id,
                                   std::string_view reason) {
  cli::JsonWriter line;
  line.begin_object()
      .field("event", "calibration")
      .field("session", id_number(session_id))
      .field("status", "failed")
      .field("reason", reason)
      .end_object();
  put(out, line);
}

}  // namespace egoreach::session
