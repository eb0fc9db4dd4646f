#include "egoreach/db/recording_writer.h"

#include <algorithm>
#include <cassert>

#include "egoreach/db/database.h"

namespace egoreach::db {

RecordingWriter::RecordingWriter(const Principal& who, const RecordingOptions& options)
    : who_(who),
      options_(options),
      ring_joints_(options.capacity_frames * options.joint_count),
      ring_times_(options.capacity_frames) {}

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::start(const DatabaseLocation& location,
                                                                const Principal& who,
                                                                const RecordingOptions& options) {
  if (options.joint_count == 0)
    return make_error("recording: joint_count must be > 0");
  if (options.capacity_frames == 0)
    return make_error("recording: capacity_frames must be > 0");
  if (options.skeleton && options.skeleton->joint_count() != options.joint_count) {
    return make_error("recording: the skeleton has " +
                      std::to_string(options.skeleton->joint_count()) + " joints, joint_count is " +
                      std::to_string(options.joint_count));
  }
  std::unique_ptr<RecordingWriter> writer(new RecordingWriter(who, options));
  std::promise<Status> opened;
  std::future<Status> opened_future = opened.get_future();
  writer->thread_ = std::thread(&RecordingWriter::run, writer.get(), location, std::move(opened));
  Status status = opened_future.get();
  if (!status) {
    writer->thread_.join();
    writer->thread_ = std::thread();
    return make_error(status.error());
  }
  return writer;
}

RecordingWriter::~RecordingWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable())
    thread_.join();
}

bool RecordingWriter::push_frame(double time_s, std::span<const JointSample> joints) {
  assert(joints.size() == options_.joint_count);
  {
    std::lock_guard lock(mutex_);
    if (pushed_ - consumed_ >= options_.capacity_frames) {
      ++dropped_;
      return false;
    }
    const std::size_t slot = static_cast<std::size_t>(pushed_ % options_.capacity_frames);
    ring_times_[slot] = time_s;
    std::copy(joints.begin(), joints.end(),
              ring_joints_.begin() + static_cast<std::ptrdiff_t>(slot * options_.joint_count));
    ++pushed_;
  }
  wake_.notify_one();
  return true;
}

std::future<Result<std::int64_t>> RecordingWriter::end_trial(const TrialRecord& trial) {
  std::future<Result<std::int64_t>> future;
  {
    std::lock_guard lock(mutex_);
    PendingTrial pending;
    pending.frames_before = pushed_;
    pending.trial = trial;
    future = pending.done.get_future();
    trials_.push_back(std::move(pending));
  }
  wake_.notify_one();
  return future;
}

std::uint64_t RecordingWriter::dropped_frames() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

void RecordingWriter::run(DatabaseLocation location, std::promise<Status> opened) {
  OpenOptions open_options;
  open_options.migrate = false;  // the game's process opened (and migrated) it already
  open_options.create_if_missing = false;
  auto db = Database::open(location, open_options);
  if (!db) {
    opened.set_value(make_error("recording writer: " + db.error()));
    return;
  }
  opened.set_value(Status{});
  TrialRepository trials(db.value());
  MotionEncoder encoder =
      options_.skeleton ? MotionEncoder(*options_.skeleton) : MotionEncoder(options_.joint_count);
  std::vector<JointSample> frame(options_.joint_count);

  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || consumed_ < pushed_ || !trials_.empty(); });
    // Frames up to the next trial boundary belong to that trial.
    const std::uint64_t limit = trials_.empty() ? pushed_ : trials_.front().frames_before;
    while (consumed_ < limit) {
      const std::size_t slot = static_cast<std::size_t>(consumed_ % options_.capacity_frames);
      const double t = ring_times_[slot];
      std::copy_n(ring_joints_.begin() + static_cast<std::ptrdiff_t>(slot * options_.joint_count),
                  options_.joint_count, frame.begin());
      ++consumed_;
      // Encode outside the lock so the game thread is never held up by it.
      lock.unlock();
      encoder.add(t, frame);
      lock.lock();
    }
    if (!trials_.empty() && consumed_ == trials_.front().frames_before) {
      PendingTrial pending = std::move(trials_.front());
      trials_.pop_front();
      lock.unlock();
      MotionBlob blob;
      blob.joint_count = options_.joint_count;
      blob.frame_count = static_cast<int>(encoder.frame_count());
      blob.bytes = encoder.take();
      pending.done.set_value(trials.commit(who_, pending.trial, blob));
      lock.lock();
      continue;
    }
    if (stopping_ && trials_.empty() && consumed_ == pushed_)
      break;
  }
}

}  // namespace egoreach::db
