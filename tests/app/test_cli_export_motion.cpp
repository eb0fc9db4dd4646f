// egoreach-cli export-motion (SPEC section 8) as a real process on a demonstration clinic:
// the BVH it writes, read back with the project's BVH reader, poses every joint of every
// frame where the stored recording has it; the database is opened read-only (a database
// of an older schema is exported without being migrated, and no file of the database
// changes); unknown trials, trials without a recording and damaged recordings are named
// errors that write nothing.
#include <QtTest>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QSqlQuery>
#include <QTemporaryDir>

#include "cli_process.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/db/database.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "motion_test_support.h"

using namespace egoreach;

class TestCliExportMotion : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void exported_bvh_matches_the_recording();
  void database_is_only_read();
  void older_schema_is_exported_unmigrated();
  void errors_name_the_trial_and_write_nothing();

 private:
  using Run = testing::CliRun;
  static Run cli(const QStringList& args) { return testing::run_cli(args); }
  QString path(const QString& name) const { return dir_.filePath(name); }
  QTemporaryDir dir_;
  QString demo_db_;
  std::int64_t with_motion_ = 0;
  std::int64_t without_motion_ = 0;
};

namespace {

std::string file_bytes(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    return {};
  return f.readAll().toStdString();
}

QByteArray digest_of(const QString& path) {
  return QCryptographicHash::hash(QByteArray::fromStdString(file_bytes(path)),
                                  QCryptographicHash::Sha256);
}

// The largest distance between the read-back BVH's forward kinematics and the recording
// (joints matched by name), metres and radians.
std::pair<double, double> distance_to(const BvhMotion& bvh, const db::MotionRecording& r) {
  double position = 0.0, rotation = 0.0;
  Pose pose = make_rest_pose(bvh.skeleton);
  std::vector<RigidTransform> global(static_cast<std::size_t>(bvh.skeleton.joint_count()));
  for (int f = 0; f < bvh.frame_count; ++f) {
    bvh.pose_at(f, pose);
    compute_global_transforms(bvh.skeleton, pose, global);
    for (int j = 0; j < r.joint_count(); ++j) {
      const JointIndex k = bvh.skeleton.find(r.skeleton.name(j));
      if (k == kNoJoint)
        return {1e9, 1e9};
      const db::JointSample& e = r.world_frame(f)[static_cast<std::size_t>(j)];
      position = std::max(position, glm::distance(glm::dvec3(global[k].translation_m),
                                                  glm::dvec3(e.position_world_m)));
      rotation =
          std::max(rotation, db::testing::rotation_angle_rad(global[k].rotation, e.rotation_world));
    }
  }
  return {position, rotation};
}

db::MotionRecording stored_recording(const QString& db_path, std::int64_t trial) {
  db::OpenOptions ro;
  ro.read_only = true;
  auto db = db::Database::open(db::DatabaseLocation::sqlite(db_path.toStdString()), ro);
  if (!db.ok())
    qFatal("%s", db.error().c_str());
  auto blob = db::TrialRepository(db.value()).motion(db::Principal::local_operator(), trial);
  if (!blob.ok() || !blob.value())
    qFatal("no recording for trial %lld", static_cast<long long>(trial));
  auto r = db::decode_motion_recording(blob.value()->bytes);
  if (!r.ok())
    qFatal("%s", r.error().c_str());
  return std::move(r).value();
}

}  // namespace

void TestCliExportMotion::initTestCase() {
  QVERIFY(dir_.isValid());
  demo_db_ = path(QStringLiteral("demo.sqlite"));
  const Run r = cli({QStringLiteral("demo"), QStringLiteral("--db"), demo_db_});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  // The demo's sessions are played by simulated patients, every trial recorded.
  auto db = db::Database::open(db::DatabaseLocation::sqlite(demo_db_.toStdString()));
  QVERIFY(db.ok());
  const db::Principal op = db::Principal::local_operator();
  auto trials = db::TrialRepository(db.value()).list_for_patient(op, 1);
  QVERIFY(trials.ok() && !trials.value().empty());
  with_motion_ = trials.value().front().id;
  QVERIFY(db::TrialRepository(db.value()).motion(op, with_motion_).value().has_value());
  // And a trial recorded without motion.
  db::SessionRepository sessions(db.value());
  auto session = sessions.start(op, 1, std::nullopt, "reaching", 1000);
  QVERIFY(session.ok());
  db::TrialRecord t;
  t.session_id = session.value().id;
  auto bare = db::TrialRepository(db.value()).commit(op, t);
  QVERIFY(bare.ok());
  without_motion_ = bare.value();
  QVERIFY(sessions.finish(op, session.value(), db::SessionStatus::kCompleted, 2000).ok());
}

void TestCliExportMotion::exported_bvh_matches_the_recording() {
  const QString out = path(QStringLiteral("reach.bvh"));
  const Run r =
      cli({QStringLiteral("export-motion"), QStringLiteral("--db"), demo_db_,
           QStringLiteral("--trial"), QString::number(with_motion_), QStringLiteral("--out"), out});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const db::MotionRecording recording = stored_recording(demo_db_, with_motion_);
  QCOMPARE(r.out.trimmed(), QStringLiteral("exported the motion of trial %1: %2 frames of %3 "
                                           "joints at 90 Hz to %4")
                                .arg(with_motion_)
                                .arg(recording.frame_count())
                                .arg(recording.joint_count())
                                .arg(out));
  auto bvh = read_bvh_file(out.toStdString());
  QVERIFY2(bvh.ok(), bvh.ok() ? "" : bvh.error().c_str());
  QCOMPARE(bvh.value().frame_count, recording.frame_count());
  QVERIFY(std::abs(bvh.value().frame_time_s - 1 / 90.0) < 1e-9);
  QCOMPARE(bvh.value().file_unit_to_m, 0.01);  // written in centimetres
  // The recorded skeleton: the seated default humanoid with its canonical names.
  QVERIFY(!recording.skeleton_inferred);
  QCOMPARE(bvh.value().skeleton.joint_count(), recording.joint_count());
  QVERIFY(bvh.value().skeleton.find("RightHand") != kNoJoint);
  const auto [position, rotation] = distance_to(bvh.value(), recording);
  QVERIFY2(position < 0.01e-3 && rotation < 1e-5,
           qPrintable(QStringLiteral("%1 m %2 rad").arg(position).arg(rotation)));
  // The hand moves: the file holds the reach, not a rest pose.
  const JointIndex hand = bvh.value().skeleton.find("RightHand");
  std::vector<RigidTransform> g0(static_cast<std::size_t>(bvh.value().skeleton.joint_count())),
      g = g0;
  compute_global_transforms(bvh.value().skeleton, bvh.value().pose_at(0), g0);
  float farthest = 0.0f;
  for (int f = 1; f < bvh.value().frame_count; ++f) {
    compute_global_transforms(bvh.value().skeleton, bvh.value().pose_at(f), g);
    farthest = std::max(farthest, glm::distance(g0[hand].translation_m, g[hand].translation_m));
  }
  QVERIFY2(farthest > 0.02f, qPrintable(QString::number(farthest)));
  // Exporting again replaces the file with the same content.
  const std::string before = file_bytes(out);
  QCOMPARE(
      cli({QStringLiteral("export-motion"), QStringLiteral("--db"), demo_db_,
           QStringLiteral("--trial"), QString::number(with_motion_), QStringLiteral("--out"), out})
          .code,
      0);
  QVERIFY(file_bytes(out) == before);
  QCOMPARE(QDir(dir_.path()).entryList({QStringLiteral("*.tmp-*")}, QDir::Files).size(), 0);
}

void TestCliExportMotion::database_is_only_read() {
  const QStringList files =
      QDir(dir_.path()).entryList({QStringLiteral("demo.sqlite*")}, QDir::Files);
  std::map<QString, QByteArray> before;
  for (const QString& f : files)
    before[f] = digest_of(path(f));
  QFile::setPermissions(demo_db_, QFileDevice::ReadOwner);  // a writer could not even open it
  const Run r = cli({QStringLiteral("export-motion"), QStringLiteral("--db"), demo_db_,
                     QStringLiteral("--trial"), QString::number(with_motion_),
                     QStringLiteral("--out"), path(QStringLiteral("ro.bvh"))});
  QFile::setPermissions(demo_db_, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QCOMPARE(QDir(dir_.path()).entryList({QStringLiteral("demo.sqlite*")}, QDir::Files), files);
  for (const QString& f : files)
    QVERIFY2(digest_of(path(f)) == before[f], qPrintable(f));
}

void TestCliExportMotion::older_schema_is_exported_unmigrated() {
  // A database at schema version 4 whose recording is in format 1 (no skeleton).
  const QString old_db = path(QStringLiteral("v4.sqlite"));
  std::vector<db::MotionFrame> frames;
  for (int f = 0; f < 50; ++f) {
    db::MotionFrame frame{f / 90.0, std::vector<db::JointSample>(2)};
    frame.joints[0].position_world_m = {0.0f, 1.0f, 0.001f * static_cast<float>(f)};
    frame.joints[1].position_world_m = {0.0f, 1.5f, 0.001f * static_cast<float>(f)};
    frames.push_back(frame);
  }
  std::string v1("EGMO\x01\x00\x02\x00", 8);
  const std::uint32_t n = 50;
  v1.append(reinterpret_cast<const char*>(&n), 4);
  for (const db::MotionFrame& f : frames) {
    v1.append(reinterpret_cast<const char*>(&f.time_s), 8);
    for (const db::JointSample& j : f.joints) {
      v1.append(reinterpret_cast<const char*>(&j.position_world_m), 12);
      const std::int16_t q[4] = {0, 0, 0, 32767};
      v1.append(reinterpret_cast<const char*>(q), 8);
    }
  }
  std::int64_t trial = 0;
  {
    db::OpenOptions v4;
    v4.target_version = 4;
    auto db = db::Database::open(db::DatabaseLocation::sqlite(old_db.toStdString()), v4);
    QVERIFY(db.ok());
    const db::Principal op = db::Principal::local_operator();
    // The patient row as version 4 stored it.
    QSqlQuery insert(db.value().connection());
    QVERIFY(insert.exec(QStringLiteral("INSERT INTO patients (pseudonym, created_at_ms, "
                                       "updated_at_ms) VALUES ('OLD', 1, 1) RETURNING id")) &&
            insert.next());
    const std::int64_t patient = insert.value(0).toLongLong();
    insert.finish();
    auto session = db::SessionRepository(db.value()).start(op, patient, std::nullopt, "g", 0);
    db::TrialRecord t;
    t.session_id = session.value().id;
    trial = db::TrialRepository(db.value()).commit(op, t, db::MotionBlob{2, 50, v1}).value();
  }
  const QString out = path(QStringLiteral("v4.bvh"));
  const Run r =
      cli({QStringLiteral("export-motion"), QStringLiteral("--db"), old_db,
           QStringLiteral("--trial"), QString::number(trial), QStringLiteral("--out"), out});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY2(r.out.contains(QStringLiteral("skeleton inferred")), qPrintable(r.out));
  auto bvh = read_bvh_file(out.toStdString());
  QVERIFY(bvh.ok());
  QCOMPARE(bvh.value().frame_count, 50);
  const Pose last = bvh.value().pose_at(49);
  QVERIFY(std::abs(last.local_translations_m[0].z - 0.049f) < 0.5e-3f);
  // Still version 4: read-only opening migrates nothing.
  db::OpenOptions ro;
  ro.read_only = true;
  ro.accept_older_schema = true;
  auto db = db::Database::open(db::DatabaseLocation::sqlite(old_db.toStdString()), ro);
  QCOMPARE(db.value().schema_version().value(), 4);
}

void TestCliExportMotion::errors_name_the_trial_and_write_nothing() {
  const QString out = path(QStringLiteral("never.bvh"));
  const auto export_motion = [&](const QString& db, const QString& trial) {
    return cli({QStringLiteral("export-motion"), QStringLiteral("--db"), db,
                QStringLiteral("--trial"), trial, QStringLiteral("--out"), out});
  };
  Run r = export_motion(demo_db_, QStringLiteral("999999"));
  QCOMPARE(r.code, 1);
  QVERIFY2(r.err.contains(QStringLiteral("no trial 999999 in ") + demo_db_), qPrintable(r.err));
  r = export_motion(demo_db_, QString::number(without_motion_));
  QCOMPARE(r.code, 1);
  QVERIFY2(r.err.contains(QStringLiteral("trial %1 of %2 has no motion recording")
                              .arg(without_motion_)
                              .arg(demo_db_)),
           qPrintable(r.err));
  r = export_motion(path(QStringLiteral("missing.sqlite")), QString::number(with_motion_));
  QCOMPARE(r.code, 1);
  QVERIFY(r.err.contains(QStringLiteral("no database at")));

  // A damaged recording: one byte of the stored blob changed.
  const QString damaged = path(QStringLiteral("damaged.sqlite"));
  QVERIFY(QFile::copy(demo_db_, damaged));
  {
    auto db = db::Database::open(db::DatabaseLocation::sqlite(damaged.toStdString()));
    QVERIFY(db.ok());
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("SELECT data FROM motion_recordings WHERE trial_id = %1")
                       .arg(with_motion_)));
    QVERIFY(q.next());
    QByteArray data = q.value(0).toByteArray();
    q.finish();
    data[40] = static_cast<char>(data[40] ^ 0x04);
    QSqlQuery u(db.value().connection());
    u.prepare(QStringLiteral("UPDATE motion_recordings SET data = ? WHERE trial_id = ?"));
    u.addBindValue(data);
    u.addBindValue(static_cast<qlonglong>(with_motion_));
    QVERIFY(u.exec());
  }
  r = export_motion(damaged, QString::number(with_motion_));
  QCOMPARE(r.code, 1);
  // The row checksum finds the change before the recording is decoded: the error names the
  // file, the row and its trial.
  QVERIFY2(r.err.contains(damaged), qPrintable(r.err));
  QVERIFY2(r.err.contains(QStringLiteral("table motion_recordings")), qPrintable(r.err));
  QVERIFY2(r.err.contains(QStringLiteral("(trial %1,").arg(with_motion_)), qPrintable(r.err));
  QVERIFY2(r.err.contains(QStringLiteral("checksum")), qPrintable(r.err));

  // Usage errors.
  r = cli({QStringLiteral("export-motion"), QStringLiteral("--db"), demo_db_,
           QStringLiteral("--trial"), QString::number(with_motion_)});
  QCOMPARE(r.code, 2);
  QVERIFY(r.err.contains(QStringLiteral("missing option --out")));
  r = export_motion(demo_db_, QStringLiteral("12abc"));
  QCOMPARE(r.code, 2);
  QVERIFY(r.err.contains(QStringLiteral("not a trial id")));
  // An output folder that does not exist.
  r = cli({QStringLiteral("export-motion"), QStringLiteral("--db"), demo_db_,
           QStringLiteral("--trial"), QString::number(with_motion_), QStringLiteral("--out"),
           path(QStringLiteral("no/such/folder/x.bvh"))});
  QCOMPARE(r.code, 1);
  QVERIFY(r.err.contains(QStringLiteral("no/such/folder")));
  QVERIFY(!QFile::exists(out));
}

QTEST_GUILESS_MAIN(TestCliExportMotion)
#include "test_cli_export_motion.moc"
