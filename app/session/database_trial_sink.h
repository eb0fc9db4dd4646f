#pragma once
// The database-backed TrialSink of a headless or played session: it starts the session, or
// claims the planned one it is given (db::SessionRepository, which takes the session's
// lease), streams every tracked frame
// into a db::RecordingWriter (a bounded ring: the game loop never waits on the disk), hands
// each finished trial with its metrics to the writer, which commits it with its motion in
// one transaction on its own thread, and prints "committed trial <n>" (1-based, flushed) as
// each commit completes, or for a planned session the JSON progress lines of
// progress_lines.h (targets shown, trials committed, the end). on_session_end waits for the last
// commits and finishes the session as completed; abort() and interrupt() end it early, keeping what
// was committed. If the process dies first, the committed trials stay and the next open of the
// database marks the session interrupted (its lease is gone). Times: the session clock in seconds;
// the database stores wall-clock milliseconds, as session_start_ms + 1000 x clock.

#include <cstdint>
#include <cstdio>
#include <deque>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "egoreach/db/recording_writer.h"
#include "egoreach/db/sessions.h"
#include "framework/scene.h"
#include "framework/trial_sink.h"

namespace egoreach::session {

struct SinkOptions {
  std::int64_t patient_id = 0;
  std::optional<std::int64_t> program_id;
  std::string game;
  std::int64_t session_start_ms = 0;   // wall clock of the session clock's zero
  std::uint16_t joint_count = 0;       // joints of the tracked skeleton
  std::optional<Skeleton> skeleton{};  // the tracked skeleton, stored with the motion
  std::FILE* progress = stdout;        // where "committed trial <n>" goes; null: nowhere
  // A session planned ahead: claimed instead of started, progress as JSON lines.
  std::optional<std::int64_t> planned_session_id;
  int trials = 0;  // the trials planned, for the progress lines
};

// The db::TrialRecord of a finished trial: the first reach's target and real-hand metrics
// (the reach the game is about; the return reach stays in the motion), the gain, the
// success, for a trial with the detection question whether the distortion was noticed, and
// the whole record as details JSON (trial_details_json.h).
db::TrialRecord to_db_trial(const games::TrialResult& trial, std::int64_t session_id,
                            std::int64_t session_start_ms);

class DatabaseTrialSink final : public games::TrialSink {
 public:
  static Result<std::unique_ptr<DatabaseTrialSink>> start(const db::Database& database,
                                                          const db::Principal& who,
                                                          const SinkOptions& options);
  ~DatabaseTrialSink() override;

  void on_frame(const games::FrameSample& frame) override;
  // A planned session's "target" progress line, for the trial of the latest frame.
  void announce_target(const games::SceneTarget& target);
  Status on_trial(const games::TrialResult& trial) override;
  // Waits for every commit, then finishes the session as completed.
  Status on_session_end(const games::SessionReport& report) override;
  // Ends the session as aborted (e.g. the game failed) at the last frame's time, keeping
  // what was committed.
  Status abort();
  // Ends the session as interrupted (what showed it stopped early: the headset's runtime
  // ended or lost the session, the window was closed) at the last frame's time, keeping
  // what was committed.
  Status interrupt();
  // Ends the session as stopped (a stop request), keeping what was committed.
  Status stop();

  std::int64_t session_id() const { return running_.id; }
  int committed() const { return committed_; }
  // Frames the recording ring had to drop (the game loop outran the disk).
  std::uint64_t dropped_frames() const { return writer_ ? writer_->dropped_frames() : dropped_; }

 private:
  DatabaseTrialSink(const db::Database& database, const db::Principal& who,
                    const SinkOptions& options, db::RunningSession running,
                    std::unique_ptr<db::RecordingWriter> writer);
  // Reports the commits that have completed, in order; `wait` blocks for all of them.
  Status collect(bool wait);
  Status finish(db::SessionStatus status, double end_time_s);

  const db::Database& database_;
  db::Principal who_;
  SinkOptions options_;
  db::RunningSession running_;
  std::unique_ptr<db::RecordingWriter> writer_;
  std::vector<db::JointSample> joints_;  // one frame, reused
  struct Pending {
    int number = 0;         // 1-based
    db::TrialRecord trial;  // without its details, for the progress line
    std::future<Result<std::int64_t>> id;
  };
  std::deque<Pending> pending_;
  int committed_ = 0;
  double last_frame_s_ = 0.0;
  int last_trial_ = 0;  // 0-based, of the latest frame
  std::uint64_t dropped_ = 0;
  std::string failure_;
  bool finished_ = false;
};

}  // namespace egoreach::session
