#pragma once
// The complete record of one trial as the JSON object stored in trials.details (SPEC
// section 4): targets and their timings, success, time-out, the gain in force, the detection
// question and its answer, the T1 dwell, every reach with the kinematic metrics of the real
// and the displayed hand (all fields) or why they are missing, the rules each was computed
// with (onset/offset, position filter, dropouts, speed peaks, SPARC), and the
// displayed-hand trajectory.
// The real hand is in the trial's motion recording (the tracked skeleton at the tracking
// rate); the displayed palm is recorded once per tracked frame too, so it is stored whole.
//
// Units: times on the session clock in seconds (TrialRecord's clock: the trial row's
// started_at_ms is the session's start + 1000 x start_s); positions in the world frame
// (Y up), metres; speeds m/s; angles radians; gain dB. An absent value and a non-finite one
// (a tracking dropout) are both null.
//
// Layout, format "egoreach.trial-details" version 2 (version 1, before the position filter,
// had no rules.filter, no movement.min_duration_s, and speed_peaks.min_peak_fraction
// instead of speed_peaks.rule: its metrics followed the rule texts stored with them):
//   { format, version, sequence, handedness, gain_db, start_s, t1_dwell_s, success,
//     timed_out, question_s, answered_s, answer ("yes" | "no" | null),
//     targets: [{ role, name, position_world_m: [x, y, z], shown_s, contact_s, activated_s }],
//     reaches: [{ target (index into targets), start_s, end_s, target_world_m,
//                 real, real_error, displayed, displayed_error }],
//     displayed_hand: { time_s: [t...], palm_world_m: [[x, y, z]...] } }
// where real and displayed are null or every metrics::ReachMetrics field by name plus
//   rules: { movement: { onset_offset_rule (text), speed_threshold_fraction, min_duration_s },
//            filter: { rule (text), cutoff_hz },
//            dropouts: { max_gap_s, min_valid_samples },
//            speed_peaks: { rule (text), min_prominence_fraction },
//            sparc: { pad_level, cutoff_hz, amplitude_threshold } }.

#include <string>

#include "egoreach/core/task/trial_record.h"

namespace egoreach::session {

inline constexpr const char* kTrialDetailsFormat = "egoreach.trial-details";
inline constexpr int kTrialDetailsVersion = 2;

// Compact JSON text of one JSON object.
std::string trial_details_json(const task::TrialRecord& record);

}  // namespace egoreach::session
