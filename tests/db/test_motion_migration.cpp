// Schema version 6 converts the motion recordings stored in format 1 to format 2, on
// SQLite and PostgreSQL: a database written at version 4 with format 1 blobs (made by the
// format 1 encoder kept for tests) is opened by this build; every recording that decodes
// is replaced by one that decodes within the tolerances of the original (checked here
// against format 1's own values), in several batches; recordings that cannot be decoded,
// or hold values the new format cannot keep, are left byte for byte and named in the
// audit log; a conversion interrupted after some batches resumes without touching what
// it already converted; new recordings are written in format 2.
#include <QtTest>

#include <filesystem>
#include <numbers>

#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "legacy_motion.h"
#include "motion_test_support.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

Q_DECLARE_METATYPE(egoreach::db::Backend)

class TestMotionMigration : public QObject {
  Q_OBJECT
 private slots:
  void old_recordings_are_converted_within_tolerance_data() { backends(); }
  void old_recordings_are_converted_within_tolerance();
  void interrupted_conversion_resumes_data() { backends(); }
  void interrupted_conversion_resumes();

 private:
  static void backends() {
    QTest::addColumn<Backend>("backend");
    QTest::newRow("sqlite") << Backend::kSqlite;
    QTest::newRow("postgresql") << Backend::kPostgres;
  }
};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A minimum-jerk reach of 20 joints as the demonstration clinic of version 4 stored it:
// joints stacked above the origin turning together, the last one moving to a target.
std::vector<MotionFrame> demo_reach(int frames, double t0) {
  std::vector<MotionFrame> out;
  for (int f = 0; f <= frames; ++f) {
    const double tau = static_cast<double>(f) / frames;
    const double s = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    MotionFrame frame{t0 + f / 90.0, std::vector<JointSample>(20)};
    for (std::size_t j = 0; j < 20; ++j) {
      frame.joints[j].position_world_m = {0.0f, 0.9f + 0.04f * static_cast<float>(j), 0.0f};
      frame.joints[j].rotation_world =
          glm::angleAxis(static_cast<float>(0.3 * s), glm::vec3(0, 1, 0));
    }
    frame.joints[19].position_world_m =
        glm::vec3(glm::dvec3(0.2, 1.0, 0.1) * (1 - s) + glm::dvec3(0.1, 1.2, 0.4) * s);
    out.push_back(frame);
  }
  return out;
}

// The world motion of a real capture, when ../shared/mocap is there; else a synthetic arm.
std::vector<MotionFrame> real_or_synthetic_motion() {
  const std::string path = std::string(EGOREACH_MOCAP_DIR) + "/source_animation-boca.bvh";
  if (std::filesystem::exists(path)) {
    auto bvh = read_bvh_file(path);
    if (bvh.ok())
      return resampled_world_motion(bvh.value(), 90.0, 3.0).frames;
  }
  qInfo("no motion capture at %s: the migration converts a synthetic arm instead", path.c_str());
  Skeleton arm;
  arm.add_joint("Chest", kNoJoint, {0, 1.3f, 0});
  arm.add_joint("UpperArm", 0, {0.2f, 0.1f, 0});
  arm.add_joint("LowerArm", 1, {0.3f, 0, 0});
  arm.add_joint("Hand", 2, {0.25f, 0, 0});
  std::vector<MotionFrame> out;
  for (int f = 0; f < 400; ++f) {
    const float t = static_cast<float>(f) / 90.0f;
    Pose pose = make_rest_pose(arm);
    pose.local_rotations[1] = glm::angleAxis(std::sin(t), glm::vec3(0, 0, 1));
    pose.local_rotations[2] = glm::angleAxis(1.2f * std::sin(1.7f * t), glm::vec3(0, 1, 0));
    out.push_back({3.0 + f / 90.0, world_samples(arm, pose)});
  }
  return out;
}

struct Legacy {
  std::string bytes;
  std::vector<MotionFrame> frames;  // what format 1 decodes to (its own quantisation)
  std::int64_t recording_id = 0;
};

Legacy legacy(const std::vector<MotionFrame>& frames, std::uint16_t joints) {
  Legacy l;
  l.bytes = encode_legacy_motion(frames, joints);
  auto decoded = decode_motion(l.bytes);
  if (!decoded.ok())
    qFatal("format 1 blob does not decode: %s", decoded.error().c_str());
  l.frames = std::move(decoded).value();
  return l;
}

struct OldBlob {
  std::string bytes;
  int joints = 20;
  int frames = 0;
};

OldBlob old_blob(const Legacy& l, int joints) {
  return {l.bytes, joints, static_cast<int>(l.frames.size())};
}

// An old database: schema version 4, one session, and a trial for each blob, stored with
// format_version 1 as builds before version 6 did. Returns the recording ids.
std::vector<std::int64_t> old_database(const DatabaseLocation& location,
                                       const std::vector<OldBlob>& blobs) {
  OpenOptions v4;
  v4.target_version = 4;
  auto db = Database::open(location, v4);
  if (!db.ok())
    qFatal("%s", db.error().c_str());
  const std::int64_t p = insert_old_patient(db.value(), "OLD");
  auto session = SessionRepository(db.value()).start(therapist(), p, std::nullopt, "g", 1000);
  std::vector<std::int64_t> ids;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    TrialRecord t;
    t.session_id = session.value().id;
    t.trial_index = static_cast<int>(i);
    auto trial = TrialRepository(db.value()).commit(therapist(), t);
    if (!trial.ok())
      qFatal("%s", trial.error().c_str());
    QSqlQuery q(db.value().connection());
    q.prepare(
        QStringLiteral("INSERT INTO motion_recordings (trial_id, format_version, "
                       "joint_count, frame_count, data) VALUES (?, 1, ?, ?, ?) RETURNING id"));
    const std::string& bytes = blobs[i].bytes;
    q.addBindValue(static_cast<qlonglong>(trial.value()));
    q.addBindValue(blobs[i].joints);
    q.addBindValue(blobs[i].frames);
    q.addBindValue(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size())));
    if (!q.exec() || !q.next())
      qFatal("insert recording failed");
    ids.push_back(q.value(0).toLongLong());
  }
  return ids;
}

struct Row {
  int format_version = 0;
  int joint_count = 0;
  int frame_count = 0;
  std::string data;
};

Row row(const Database& db, std::int64_t id) {
  QSqlQuery q(db.connection());
  q.prepare(
      QStringLiteral("SELECT format_version, joint_count, frame_count, data FROM "
                     "motion_recordings WHERE id = ?"));
  q.addBindValue(static_cast<qlonglong>(id));
  if (!q.exec() || !q.next())
    qFatal("no recording %lld", static_cast<long long>(id));
  const QByteArray data = q.value(3).toByteArray();
  return {q.value(0).toInt(), q.value(1).toInt(), q.value(2).toInt(),
          std::string(data.constData(), static_cast<std::size_t>(data.size()))};
}

std::vector<AuditEntry> migration_audit(const Database& db) {
  auto entries = AuditLog(db).list(Principal::local_operator());
  std::vector<AuditEntry> out;
  for (const AuditEntry& e : entries.value()) {
    if (e.action == "migrate")
      out.push_back(e);
  }
  return out;
}

}  // namespace

void TestMotionMigration::old_recordings_are_converted_within_tolerance() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);

  std::vector<Legacy> good;
  const std::vector<MotionFrame> real = real_or_synthetic_motion();
  good.push_back(legacy(real, static_cast<std::uint16_t>(real.front().joints.size())));
  good.push_back(legacy(demo_reach(150, 10.0), 20));
  good.push_back(legacy({}, 20));  // an empty recording
  for (int k = 0; k < 70; ++k)     // enough for several batches
    good.push_back(legacy(demo_reach(20 + k, 100.0 + k), 20));
  // Undecodable in format 1, or holding what the new format cannot keep.
  std::string truncated = good[1].bytes.substr(0, good[1].bytes.size() - 3);
  std::string bad_magic = good[1].bytes;
  bad_magic[1] = 'X';
  std::vector<MotionFrame> with_nan = demo_reach(30, 0.0);
  with_nan[12].joints[4].position_world_m.y = std::numeric_limits<float>::quiet_NaN();
  const std::string nan_blob = encode_legacy_motion(with_nan, 20);
  std::vector<std::string> kept{truncated, bad_magic, nan_blob};

  std::vector<OldBlob> blobs;
  for (const Legacy& l : good)
    blobs.push_back(
        old_blob(l, static_cast<int>(l.frames.empty() ? 20 : l.frames[0].joints.size())));
  for (const std::string& k : kept)
    blobs.push_back({k, 20, 151});
  const std::vector<std::int64_t> ids = old_database(scratch.location(), blobs);
  for (std::size_t i = 0; i < good.size(); ++i)
    good[i].recording_id = ids[i];

  auto db = Database::open(scratch.location());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  QCOMPARE(db.value().schema_version().value(), latest_schema_version());

  std::size_t before = 0, after = 0;
  for (const Legacy& l : good) {
    const Row r = row(db.value(), l.recording_id);
    QCOMPARE(r.format_version, 2);
    QCOMPARE(motion_format_version(r.data), std::optional<std::uint16_t>(2));
    QCOMPARE(r.frame_count, static_cast<int>(l.frames.size()));  // the row's counts stay
    QCOMPARE(r.joint_count, l.frames.empty() ? 20 : static_cast<int>(l.frames[0].joints.size()));
    auto decoded = decode_motion(r.data);
    QVERIFY2(decoded.ok(), decoded.ok() ? "" : decoded.error().c_str());
    QCOMPARE(decoded.value().size(), l.frames.size());
    const MotionErrors e = compare_motion(l.frames, decoded.value());
    QVERIFY2(e.position_m <= 0.5e-3 && e.rotation_rad <= 0.05 * kDeg && e.time_s <= 1e-6,
             qPrintable(QStringLiteral("recording %1: %2 mm %3 deg")
                            .arg(l.recording_id)
                            .arg(e.position_m * 1e3)
                            .arg(e.rotation_rad / kDeg)));
    before += l.bytes.size();
    after += r.data.size();
  }
  qInfo(
      "%zu recordings converted: %zu bytes in format 1, %zu in format 2 (the real capture "
      "alone: %zu to %zu)",
      good.size(), before, after, good[0].bytes.size(), row(db.value(), ids[0]).data.size());
  QVERIFY(after * 10 < before);

  // The kept ones are byte for byte what they were, still in format 1, each in the audit
  // log with the reason; one more row sums the conversion up.
  const std::vector<AuditEntry> audit = migration_audit(db.value());
  QCOMPARE(audit.size(), kept.size() + 1);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const std::int64_t id = ids[good.size() + k];
    const Row r = row(db.value(), id);
    QCOMPARE(r.format_version, 1);
    QVERIFY(r.data == kept[k]);
    const auto entry = std::find_if(audit.begin(), audit.end(),
                                    [&](const AuditEntry& e) { return e.row_id == id; });
    QVERIFY(entry != audit.end());
    QCOMPARE(entry->table_name, std::string("motion_recordings"));
    QVERIFY2(entry->details.find("kept in format 1") != std::string::npos, entry->details.c_str());
  }
  const auto summary = std::find_if(audit.begin(), audit.end(),
                                    [](const AuditEntry& e) { return !e.row_id.has_value(); });
  QVERIFY(summary != audit.end());
  QVERIFY2(summary->details.find(std::to_string(good.size()) + " motion recordings converted") !=
               std::string::npos,
           summary->details.c_str());
  QVERIFY(summary->details.find("3 kept in format 1") != std::string::npos);
  QVERIFY(std::find_if(audit.begin(), audit.end(), [&](const AuditEntry& e) {
            return e.row_id == ids[good.size() + 2] &&
                   e.details.find("not finite") != std::string::npos;
          }) != audit.end());

  // The repository reads both formats, and new recordings are format 2.
  TrialRepository trials(db.value());
  auto sessions = SessionRepository(db.value()).start(therapist(), 1, std::nullopt, "g", 5000);
  QVERIFY(sessions.ok());
  MotionEncoder encoder(3);
  encoder.add(0.0, std::vector<JointSample>(3));
  MotionBlob blob{3, 1, encoder.take()};
  TrialRecord t;
  t.session_id = sessions.value().id;
  auto fresh = trials.commit(therapist(), t, blob);
  QVERIFY(fresh.ok());
  QSqlQuery q(db.value().connection());
  QVERIFY(q.exec(QStringLiteral("SELECT format_version FROM motion_recordings WHERE trial_id = %1")
                     .arg(fresh.value())));
  QVERIFY(q.next());
  QCOMPARE(q.value(0).toInt(), 2);

  // Opening again converts nothing more and reports nothing more.
  db = Database::open(scratch.location());
  QVERIFY(db.ok());
  QCOMPARE(migration_audit(db.value()).size(), kept.size() + 1);
}

void TestMotionMigration::interrupted_conversion_resumes() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  std::vector<Legacy> recordings;
  std::vector<OldBlob> blobs;
  for (int k = 0; k < 6; ++k) {
    recordings.push_back(legacy(demo_reach(40 + k, k), 20));
    blobs.push_back(old_blob(recordings.back(), 20));
  }
  const std::vector<std::int64_t> ids = old_database(scratch.location(), blobs);
  // A conversion that stopped after its first batch: two recordings already in format 2,
  // the schema still at version 4.
  std::vector<std::string> converted_earlier;
  {
    OpenOptions v4;
    v4.target_version = 4;
    auto db = Database::open(scratch.location(), v4);
    QVERIFY(db.ok());
    for (int k = 0; k < 2; ++k) {
      MotionEncoder encoder(20);
      for (const MotionFrame& f : recordings[static_cast<std::size_t>(k)].frames)
        encoder.add(f.time_s, f.joints);
      converted_earlier.push_back(encoder.take());
      QSqlQuery q(db.value().connection());
      q.prepare(
          QStringLiteral("UPDATE motion_recordings SET format_version = 2, data = ? WHERE id = ?"));
      q.addBindValue(QByteArray(converted_earlier.back().data(),
                                static_cast<qsizetype>(converted_earlier.back().size())));
      q.addBindValue(static_cast<qlonglong>(ids[static_cast<std::size_t>(k)]));
      QVERIFY(q.exec());
    }
    QCOMPARE(db.value().schema_version().value(), 4);
  }
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  QCOMPARE(db.value().schema_version().value(), latest_schema_version());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const Row r = row(db.value(), ids[k]);
    QCOMPARE(r.format_version, 2);
    if (k < 2)
      QVERIFY(r.data == converted_earlier[k]);  // not converted twice
    auto decoded = decode_motion(r.data);
    QVERIFY(decoded.ok());
    const MotionErrors e = compare_motion(recordings[k].frames, decoded.value());
    QVERIFY(e.position_m <= 0.5e-3 && e.rotation_rad <= 0.05 * kDeg);
  }
  const std::vector<AuditEntry> audit = migration_audit(db.value());
  QCOMPARE(audit.size(), std::size_t{1});
  QVERIFY2(audit[0].details.find("4 motion recordings converted") != std::string::npos,
           audit[0].details.c_str());
}

QTEST_GUILESS_MAIN(TestMotionMigration)
#include "test_motion_migration.moc"
