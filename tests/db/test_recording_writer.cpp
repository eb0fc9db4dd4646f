// The background recording writer: every pushed frame lands in its trial's recording in
// order, each trial commits with its motion, the producer never blocks (a full ring drops
// and counts frames instead), and destruction commits what was handed over.
#include <QtTest>

#include <chrono>

#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/recording_writer.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestRecordingWriter : public QObject {
  Q_OBJECT
 private slots:
  void trials_commit_with_their_own_frames();
  void full_ring_drops_without_blocking();
  void destruction_commits_pending_trials();
  void unopenable_database_is_an_error();
  void the_tracked_skeleton_is_stored();
};

namespace {

struct Fixture {
  ScratchDatabase scratch{Backend::kSqlite};
  std::optional<Database> db;
  std::int64_t patient = 0;
  std::optional<RunningSession> session;

  Fixture() {
    db.emplace(std::move(Database::open(scratch.location()).value()));
    patient = PatientRepository(*db).create(therapist(), patient_named("REC")).value();
    session.emplace(std::move(
        SessionRepository(*db).start(therapist(), patient, std::nullopt, "reach-targets").value()));
  }
  TrialRecord trial(int index) const {
    TrialRecord t;
    t.session_id = session->id;
    t.trial_index = index;
    t.started_at_ms = index * 1000;
    t.ended_at_ms = index * 1000 + 500;
    t.success = true;
    return t;
  }
};

std::vector<JointSample> pose(int frame, int joints) {
  std::vector<JointSample> out(static_cast<std::size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    // Position encodes (frame, joint) so order and ownership can be checked exactly.
    out[static_cast<std::size_t>(j)].position_world_m = {static_cast<float>(frame),
                                                         static_cast<float>(j), 0.5f};
  }
  return out;
}

}  // namespace

void TestRecordingWriter::trials_commit_with_their_own_frames() {
  Fixture fx;
  auto writer = RecordingWriter::start(fx.scratch.location(), therapist(), {4, 1000});
  QVERIFY2(writer.ok(), writer.ok() ? "" : writer.error().c_str());
  // Trial 0 gets frames 0..89, trial 1 frames 90..134.
  for (int f = 0; f < 90; ++f)
    QVERIFY(writer.value()->push_frame(f / 90.0, pose(f, 4)));
  auto t0 = writer.value()->end_trial(fx.trial(0));
  for (int f = 90; f < 135; ++f)
    QVERIFY(writer.value()->push_frame(f / 90.0, pose(f, 4)));
  auto t1 = writer.value()->end_trial(fx.trial(1));
  const Result<std::int64_t> id0 = t0.get();
  const Result<std::int64_t> id1 = t1.get();
  QVERIFY2(id0.ok(), id0.ok() ? "" : id0.error().c_str());
  QVERIFY(id1.ok());
  TrialRepository trials(*fx.db);
  auto m0 = trials.motion(therapist(), id0.value());
  auto m1 = trials.motion(therapist(), id1.value());
  QVERIFY(m0.ok() && m0.value().has_value() && m1.ok() && m1.value().has_value());
  QCOMPARE(m0.value()->frame_count, 90);
  QCOMPARE(m1.value()->frame_count, 45);
  auto frames = decode_motion(m1.value()->bytes);
  QVERIFY(frames.ok());
  for (int i = 0; i < 45; ++i) {
    const MotionFrame& f = frames.value()[static_cast<std::size_t>(i)];
    // Within the format's tolerances (motion_format.h).
    QVERIFY(std::abs(f.time_s - (90 + i) / 90.0) <= kMotionTimeTolerance_s);
    QVERIFY(glm::distance(f.joints[3].position_world_m,
                          glm::vec3(static_cast<float>(90 + i), 3.0f, 0.5f)) <=
            kMotionPositionTolerance_m);
  }
  QCOMPARE(writer.value()->dropped_frames(), std::uint64_t{0});
  QCOMPARE(trials.list_for_session(therapist(), fx.session->id).value().size(), std::size_t{2});
}

void TestRecordingWriter::full_ring_drops_without_blocking() {
  Fixture fx;
  auto writer = RecordingWriter::start(fx.scratch.location(), therapist(), {2, 8});
  QVERIFY(writer.ok());
  // Hold the database's write lock so the writer cannot commit: the game must go on.
  auto blocker = Database::open(fx.scratch.location());
  QVERIFY(blocker.ok());
  QSqlQuery lock(blocker.value().connection());
  QVERIFY(lock.exec(QStringLiteral("BEGIN IMMEDIATE")));
  auto pending = writer.value()->end_trial(fx.trial(0));  // the writer now waits for the lock
  int accepted = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int f = 0; f < 100; ++f)
    accepted += writer.value()->push_frame(f, pose(f, 2)) ? 1 : 0;
  const auto spent = std::chrono::steady_clock::now() - t0;
  // The ring holds 8 frames: the rest are dropped and counted, and pushing never waited
  // on the disk (100 pushes in well under the 10 s busy timeout the writer is stuck in).
  QCOMPARE(accepted, 8);
  QCOMPARE(writer.value()->dropped_frames(), std::uint64_t{92});
  QVERIFY(spent < std::chrono::seconds(1));
  QVERIFY(lock.exec(QStringLiteral("COMMIT")));
  QVERIFY(pending.get().ok());
}

void TestRecordingWriter::destruction_commits_pending_trials() {
  Fixture fx;
  std::future<Result<std::int64_t>> last;
  {
    auto writer = RecordingWriter::start(fx.scratch.location(), therapist(), {1, 100});
    QVERIFY(writer.ok());
    for (int t = 0; t < 5; ++t) {
      for (int f = 0; f < 10; ++f)
        writer.value()->push_frame(f, pose(f, 1));
      last = writer.value()->end_trial(fx.trial(t));
    }
  }
  QVERIFY(last.get().ok());
  auto trials = TrialRepository(*fx.db).list_for_session(therapist(), fx.session->id);
  QCOMPARE(trials.value().size(), std::size_t{5});
  for (const Trial& t : trials.value()) {
    QCOMPARE(TrialRepository(*fx.db).motion(therapist(), t.id).value()->frame_count, 10);
  }
}

void TestRecordingWriter::unopenable_database_is_an_error() {
  auto writer = RecordingWriter::start(DatabaseLocation::sqlite("/nonexistent-folder/x.sqlite"),
                                       therapist(), {1, 10});
  QVERIFY(!writer.ok());
  QVERIFY2(writer.error().find("/nonexistent-folder") != std::string::npos, writer.error().c_str());
  QVERIFY(!RecordingWriter::start(DatabaseLocation::sqlite("/tmp/x.sqlite"), therapist(), {0, 10})
               .ok());
}

void TestRecordingWriter::the_tracked_skeleton_is_stored() {
  Fixture fx;
  Skeleton arm;
  arm.add_joint("Chest", kNoJoint, {0, 1.3f, 0});
  arm.add_joint("RightUpperArm", 0, {-0.2f, 0.1f, 0});
  arm.add_joint("RightHand", 1, {-0.55f, 0, 0});
  RecordingOptions options{3, 100};
  options.skeleton = arm;
  auto writer = RecordingWriter::start(fx.scratch.location(), therapist(), options);
  QVERIFY(writer.ok());
  const Pose rest = make_rest_pose(arm);
  std::vector<RigidTransform> global(3);
  compute_global_transforms(arm, rest, global);
  std::vector<JointSample> joints;
  for (const RigidTransform& g : global)
    joints.push_back({g.translation_m, g.rotation});
  for (int f = 0; f < 20; ++f)
    QVERIFY(writer.value()->push_frame(f / 90.0, joints));
  auto id = writer.value()->end_trial(fx.trial(0)).get();
  QVERIFY(id.ok());
  auto blob = TrialRepository(*fx.db).motion(therapist(), id.value());
  auto recording = decode_motion_recording(blob.value()->bytes);
  QVERIFY(recording.ok());
  QVERIFY(!recording.value().skeleton_inferred);
  for (int j = 0; j < 3; ++j) {
    QCOMPARE(recording.value().skeleton.name(j), arm.name(j));
    QCOMPARE(recording.value().skeleton.parent(j), arm.parent(j));
    QCOMPARE(recording.value().skeleton.rest_offset_m(j), arm.rest_offset_m(j));
  }
  // A skeleton that is not the one of the frames is refused at start.
  options.joint_count = 4;
  auto wrong = RecordingWriter::start(fx.scratch.location(), therapist(), options);
  QVERIFY(!wrong.ok());
  QVERIFY2(wrong.error().find("3 joints") != std::string::npos, wrong.error().c_str());
}

QTEST_GUILESS_MAIN(TestRecordingWriter)
#include "test_recording_writer.moc"
