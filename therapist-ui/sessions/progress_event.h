#pragma once
// One progress line of egoreach-play --session (app/session/progress_lines.h: a JSON object
// per line), as the live monitor reads it. Gains in dB, positions metres (world frame).

#include <cstdint>
#include <optional>

#include <QString>

#include "egoreach/db/trials.h"

namespace egoreach::ui {

struct ProgressEvent {
  enum class Kind { kSession, kTarget, kTrial, kEnd };
  Kind kind = Kind::kSession;
  std::int64_t session_id = 0;
  int trials = 0;          // planned (session, trial)
  int committed = 0;       // trials committed so far (trial, end)
  double gain_db = 0.0;    // the session's (session) or the trial's (trial)
  QString policy, reason;  // session
  QString target;          // target: its name
  QString status;          // end: the session's status code
  db::TrialRecord trial;   // target: trial_index; trial: the committed trial's record
};

// Empty for a line that is not a progress line (the summary at the end, a malformed line).
std::optional<ProgressEvent> parse_progress_line(const QString& line);

}  // namespace egoreach::ui
