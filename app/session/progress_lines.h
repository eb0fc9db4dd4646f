#pragma once
// The progress lines of a session played with --session (the dashboard's live monitor reads
// them): one JSON object per line on standard output, flushed at once, the field "event"
// first. A stable interface (README, "egoreach-play"):
//   {"event": "session", "session": ID, "game": G, "trials": N, "gain_db": dB,
//    "policy": P, "reason": R}                        once the session is claimed
//   {"event": "target", "session": ID, "trial": K, "target": NAME,
//    "x_m": X, "y_m": Y, "z_m": Z}                    when trial K's target is shown
//   {"event": "trial", "session": ID, "trial": K, "trials": N, "committed": C,
//    "success": B, "gain_db": dB[, "movement_time_s": S, "peak_speed_m_s": V,
//    "path_length_ratio": R, "sparc": Q]}            when trial K has committed
//   {"event": "end", "session": ID, "status": S, "committed": C}
//                                                      when the session has ended
//   {"event": "calibration", "session": ID, "status": "calibrated", "attempts": A,
//    "eye_height_m": E, "stature_m": H, "shoulder_width_m": W, "upper_arm_m": U,
//    "forearm_m": F, "grips": {"left": {"wrist_in_grip_m": {"x": X, "y": Y, "z": Z},
//    "distal": {..}, "radial": {..}, "palmar": {..}}, "right": {..}}}
//   {"event": "calibration", "session": ID, "status": "failed", "reason": R}
//                                                      --xr: the in-headset calibration's
//                                                      outcome, before the session line
// K is 1-based; C counts the trials committed so far; a metric that could not be measured
// is left out. Positions are metres in the world frame; gains dB. Any other line (the
// summary at the end) is not JSON.

#include <cstdint>
#include <cstdio>
#include <string_view>

#include "egoreach/core/calibration/gain_policy.h"
#include "egoreach/core/tracking/headset_calibration.h"
#include "egoreach/db/trials.h"
#include "framework/scene.h"

namespace egoreach::session {

void print_session_line(std::FILE* out, std::int64_t session_id, std::string_view game, int trials,
                        const calibration::GainDecision& gain);
void print_target_line(std::FILE* out, std::int64_t session_id, int trial,
                       const games::SceneTarget& target);
void print_trial_line(std::FILE* out, int trials, int committed, const db::TrialRecord& trial);
// The grips' offsets are in each grip's frame (tracking/grip_offset.h).
void print_calibration_line(std::FILE* out, std::int64_t session_id, int attempts,
                            const tracking::HeadsetCalibration& calibration);
void print_calibration_failed_line(std::FILE* out, std::int64_t session_id,
                                   std::string_view reason);
void print_end_line(std::FILE* out, std::int64_t session_id, std::string_view status,
                    int committed);

}  // namespace egoreach::session
