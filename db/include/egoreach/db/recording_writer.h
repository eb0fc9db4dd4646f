#pragma once
// RecordingWriter: records a running session from a game loop without ever waiting on
// the disk. push_frame() copies one pose into a bounded ring buffer (no allocation, one
// short mutex hold, never blocked by I/O: when the ring is full the frame is dropped and
// counted); end_trial() hands the trial over. A background thread with its own database
// connection encodes the frames as they come (motion_format.h: a chunk of frames at a
// time) and commits each trial with its motion recording in one transaction, then fulfils
// the trial's future with its id.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <thread>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/db/database_location.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/principal.h"
#include "egoreach/db/trials.h"

namespace egoreach::db {

struct RecordingOptions {
  std::uint16_t joint_count = 0;          // joints per frame, > 0
  std::size_t capacity_frames = 90 * 60;  // one minute at 90 Hz before frames drop
  // The tracked skeleton (joint_count joints), stored in every recording; without it
  // each recording gets a skeleton inferred from its motion.
  std::optional<Skeleton> skeleton{};
};

class RecordingWriter {
 public:
  // Opens the writer's own connection to `location` on its thread; an error when it
  // cannot, or when the options are inconsistent.
  static Result<std::unique_ptr<RecordingWriter>> start(const DatabaseLocation& location,
                                                        const Principal& who,
                                                        const RecordingOptions& options);
  // Commits every trial already handed over, then stops; frames pushed after the last
  // end_trial() belong to no trial and are discarded.
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  // Game thread. `joints` has joint_count entries; time in seconds. False when the frame
  // was dropped because the ring was full.
  bool push_frame(double time_s, std::span<const JointSample> joints);
  // Game thread. The frames pushed since the previous end_trial() become this trial's
  // motion. The future gives the trial id once committed, or the error.
  std::future<Result<std::int64_t>> end_trial(const TrialRecord& trial);

  std::uint64_t dropped_frames() const;

 private:
  struct PendingTrial {
    std::uint64_t frames_before = 0;  // frame sequence number at end_trial()
    TrialRecord trial;
    std::promise<Result<std::int64_t>> done;
  };

  RecordingWriter(const Principal& who, const RecordingOptions& options);
  void run(DatabaseLocation location, std::promise<Status> opened);

  Principal who_;
  RecordingOptions options_;
  std::vector<JointSample> ring_joints_;  // capacity x joint_count
  std::vector<double> ring_times_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::uint64_t pushed_ = 0;    // frames accepted so far
  std::uint64_t consumed_ = 0;  // frames the writer has taken
  std::uint64_t dropped_ = 0;
  std::deque<PendingTrial> trials_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace egoreach::db
