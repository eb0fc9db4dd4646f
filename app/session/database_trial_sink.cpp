#include "session/database_trial_sink.h"

#include <chrono>
#include <cmath>

#include "session/progress_lines.h"
#include "session/trial_details_json.h"

namespace egoreach::session {
namespace {

std::int64_t to_ms(std::int64_t start_ms, double time_s) {
  return start_ms + static_cast<std::int64_t>(std::llround(time_s * 1000.0));
}

}  // namespace

db::TrialRecord to_db_trial(const games::TrialResult& trial, std::int64_t session_id,
                            std::int64_t session_start_ms) {
  const task::TrialRecord& r = trial.record;
  db::TrialRecord out;
  out.session_id = session_id;
  out.trial_index = trial.index;
  out.started_at_ms = to_ms(session_start_ms, r.start_s);
  double end_s = r.start_s;
  if (!r.real_hand.empty())
    end_s = r.real_hand.back().time_s;
  if (r.answered_s)
    end_s = std::max(end_s, *r.answered_s);
  out.ended_at_ms = to_ms(session_start_ms, end_s);
  if (r.targets.size() > 1)
    out.target_pos_world_m = glm::dvec3(r.targets[1].position_world_m);
  out.gain_db = r.gain_db;
  out.success = r.success;
  for (const task::ReachRecord& reach : r.reaches) {
    if (reach.target != 1 || !reach.real)
      continue;
    out.movement_time_s = reach.real->movement_time_s;
    out.peak_speed_m_s = reach.real->peak_speed_m_per_s;
    out.path_length_ratio = reach.real->path_length_ratio;
    out.sparc = reach.real->sparc;
    out.ldlj = reach.real->ldlj;
  }
  if (r.answer)
    out.detected = *r.answer == calibration::Answer::no;
  out.details_json = trial_details_json(r);
  return out;
}

Result<std::unique_ptr<DatabaseTrialSink>> DatabaseTrialSink::start(const db::Database& database,
                                                                    const db::Principal& who,
                                                                    const SinkOptions& options) {
  if (options.joint_count == 0)
    return make_error("session: the tracked skeleton has no joints");
  db::SessionRepository sessions(database);
  auto running = options.planned_session_id
                     ? sessions.claim(who, *options.planned_session_id, options.session_start_ms)
                     : sessions.start(who, options.patient_id, options.program_id, options.game,
                                      options.session_start_ms);
  if (!running)
    return Error{running.error()};
  db::RecordingOptions recording;
  recording.joint_count = options.joint_count;
  recording.skeleton = options.skeleton;
  auto writer = db::RecordingWriter::start(database.location(), who, recording);
  if (!writer) {
    (void)db::SessionRepository(database).finish(who, running.value(), db::SessionStatus::kAborted,
                                                 options.session_start_ms);
    return Error{writer.error()};
  }
  return std::unique_ptr<DatabaseTrialSink>(new DatabaseTrialSink(
      database, who, options, std::move(running).value(), std::move(writer).value()));
}

DatabaseTrialSink::DatabaseTrialSink(const db::Database& database, const db::Principal& who,
                                     const SinkOptions& options, db::RunningSession running,
                                     std::unique_ptr<db::RecordingWriter> writer)
    : database_(database),
      who_(who),
      options_(options),
      running_(std::move(running)),
      writer_(std::move(writer)),
      joints_(options.joint_count) {}

DatabaseTrialSink::~DatabaseTrialSink() {
  // A sink dropped without an end (an error path): what was handed over still commits (the
  // writer's destructor), and the session ends aborted rather than staying active.
  if (!finished_)
    (void)abort();
}

void DatabaseTrialSink::on_frame(const games::FrameSample& frame) {
  last_frame_s_ = frame.time_s;
  last_trial_ = frame.trial;
  const std::size_t n = std::min(joints_.size(), frame.tracked_global.size());
  for (std::size_t j = 0; j < n; ++j) {
    joints_[j].position_world_m = frame.tracked_global[j].translation_m;
    joints_[j].rotation_world = frame.tracked_global[j].rotation;
  }
  (void)writer_->push_frame(frame.time_s, joints_);  // a full ring drops and counts the frame
  (void)collect(false);
}

void DatabaseTrialSink::announce_target(const games::SceneTarget& target) {
  if (options_.planned_session_id && options_.progress != nullptr)
    print_target_line(options_.progress, running_.id, last_trial_ + 1, target);
}

Status DatabaseTrialSink::on_trial(const games::TrialResult& trial) {
  if (Status s = collect(false); !s)
    return s;
  const db::TrialRecord record = to_db_trial(trial, running_.id, options_.session_start_ms);
  // What the progress line tells, without the details (kilobytes of JSON).
  db::TrialRecord summary;
  summary.session_id = record.session_id;
  summary.trial_index = record.trial_index;
  summary.success = record.success;
  summary.gain_db = record.gain_db;
  summary.movement_time_s = record.movement_time_s;
  summary.peak_speed_m_s = record.peak_speed_m_s;
  summary.path_length_ratio = record.path_length_ratio;
  summary.sparc = record.sparc;
  pending_.push_back({trial.index + 1, summary, writer_->end_trial(record)});
  return {};
}

Status DatabaseTrialSink::collect(bool wait) {
  while (!pending_.empty()) {
    Pending& next = pending_.front();
    if (!wait && next.id.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
      break;
    const Result<std::int64_t> id = next.id.get();
    if (!id.ok()) {
      if (failure_.empty())
        failure_ = "trial " + std::to_string(next.number) + " was not committed: " + id.error();
    } else {
      ++committed_;
      if (options_.progress != nullptr && options_.planned_session_id) {
        print_trial_line(options_.progress, options_.trials, committed_, next.trial);
      } else if (options_.progress != nullptr) {
        std::fprintf(options_.progress, "committed trial %d\n", next.number);
        std::fflush(options_.progress);
      }
    }
    pending_.pop_front();
  }
  if (!failure_.empty())
    return make_error(failure_);
  return {};
}

Status DatabaseTrialSink::finish(db::SessionStatus status, double end_time_s) {
  const Status collected = collect(true);
  dropped_ = writer_->dropped_frames();
  writer_.reset();  // its thread and connection end before the session does
  finished_ = true;
  // A session that lost a trial did not complete.
  const db::SessionStatus final_status = collected.ok() ? status : db::SessionStatus::kAborted;
  const Status ended = db::SessionRepository(database_).finish(
      who_, running_, final_status, to_ms(options_.session_start_ms, end_time_s));
  if (options_.planned_session_id && options_.progress != nullptr && ended.ok()) {
    print_end_line(options_.progress, running_.id, db::session_status_name(final_status),
                   committed_);
  }
  if (!collected)
    return collected;
  return ended;
}

Status DatabaseTrialSink::on_session_end(const games::SessionReport& report) {
  return finish(db::SessionStatus::kCompleted, report.end_time_s);
}

Status DatabaseTrialSink::abort() {
  if (finished_)
    return {};
  return finish(db::SessionStatus::kAborted, last_frame_s_);
}

Status DatabaseTrialSink::stop() {
  if (finished_)
    return {};
  return finish(db::SessionStatus::kStopped, last_frame_s_);
}

Status DatabaseTrialSink::interrupt() {
  if (finished_)
    return {};
  return finish(db::SessionStatus::kInterrupted, last_frame_s_);
}

}  // namespace egoreach::session
