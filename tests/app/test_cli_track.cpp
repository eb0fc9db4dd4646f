// egoreach-cli track end to end (SPEC section 8): the real recording rebuilt from its
// headset and controller poses, written with the input's hierarchy, channels, units, frame
// count and frame time; the printed per-joint errors agree with errors computed here from the
// two files alone; the targets are met, trackers do better; controllers held off the default
// (--grip-offset) miss the wrist target until --calibrate-grips measures the hold, whose
// printed offset matches the hold given; a default-humanoid file works
// without the fixtures; bad options and inputs are clear errors that write nothing.
#include <QtTest>

#include <QFileInfo>
#include <QTemporaryDir>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../core/support/file_fixtures.h"
#include "../core/support/mocap_fixtures.h"
#include "cli_process.h"
#include "humanoid_bvh.h"

using namespace egoreach;
using namespace egoreach::test;
using egoreach::testing::CliRun;
using egoreach::testing::run_cli;

class TestCliTrack : public QObject {
  Q_OBJECT
 private slots:
  void recording_is_rebuilt_with_its_layout();
  void printed_errors_match_the_files();
  void trackers_do_better();
  void an_off_default_grip_is_measured();
  void default_humanoid_file_without_the_fixtures();
  void bad_input_is_a_clear_error_and_writes_nothing();

 private:
  QTemporaryDir dir_;
  QString tmp(const char* name) { return dir_.filePath(name); }
};

namespace {

QJsonObject summary_of(const QString& out) {
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(out.toUtf8(), &error);
  if (error.error != QJsonParseError::NoError || !document.isObject())
    qFatal("not a JSON object: %s", qPrintable(out.left(300)));
  return document.object();
}

QString recording() {
  return QString::fromStdString(mocap_path("source_animation-boca.bvh"));
}

// Mean distance of a joint's positions in two motions of the same skeleton.
double mean_distance(const BvhMotion& a, const BvhMotion& b, JointIndex joint) {
  double sum = 0.0;
  for (int f = 0; f < a.frame_count; ++f) {
    sum += glm::distance(global_transforms_at(a, f)[joint].translation_m,
                         global_transforms_at(b, f)[joint].translation_m);
  }
  return sum / a.frame_count;
}

}  // namespace

void TestCliTrack::recording_is_rebuilt_with_its_layout() {
  EGOREACH_REQUIRE_MOCAP();
  const CliRun run = run_cli({"track", "--in", recording(), "--out", tmp("rebuilt.bvh"), "--body",
                              QString::fromStdString(mocap_path("source_surface.csv"))});
  QVERIFY2(run.code == 0, qPrintable(run.err));
  const QJsonObject summary = summary_of(run.out);
  QCOMPARE(summary["command"].toString(), QString("track"));
  QCOMPARE(summary["frames"].toInt(), 948);
  QCOMPARE(summary["lag_frames"].toInt(), 0);
  QCOMPARE(summary["trackers"].toArray().size(), 0);
  const QJsonObject targets = summary["targets"].toObject();
  for (const char* joint : {"wrist", "shoulder", "elbow"}) {
    QVERIFY2(targets[joint].toObject()["met"].toBool(), joint);
  }
  QVERIFY(targets["wrist"].toObject()["mean_m"].toDouble() <= 0.01);
  QVERIFY(targets["elbow"].toObject()["p95_m"].toDouble() <= 0.08);
  QVERIFY(summary["contacts"].toObject().contains("RightHand"));

  const BvhMotion input = load_motion("source_animation-boca.bvh");
  auto output = read_bvh_file(tmp("rebuilt.bvh").toStdString());
  QVERIFY2(output, output ? "" : output.error().c_str());
  const BvhMotion& out = output.value();
  QCOMPARE(out.frame_count, input.frame_count);
  QCOMPARE(out.frame_time_s, input.frame_time_s);
  QCOMPARE(out.file_unit_to_m, input.file_unit_to_m);
  QCOMPARE(out.channels_per_frame, input.channels_per_frame);
  QCOMPARE(out.skeleton.joint_count(), input.skeleton.joint_count());
  const QJsonObject joints = summary["joints"].toObject();
  QCOMPARE(joints.size(), input.skeleton.joint_count());
  for (JointIndex j = 0; j < input.skeleton.joint_count(); ++j) {
    QCOMPARE(out.skeleton.name(j), input.skeleton.name(j));
    QCOMPARE(out.skeleton.parent(j), input.skeleton.parent(j));
    QVERIFY(out.skeleton.rest_offset_m(j) == input.skeleton.rest_offset_m(j));
    QVERIFY(out.channels[j] == input.channels[j]);
    QVERIFY(joints.contains(QString::fromStdString(input.skeleton.name(j))));
  }
}

void TestCliTrack::printed_errors_match_the_files() {
  EGOREACH_REQUIRE_MOCAP();
  const CliRun run = run_cli({"track", "--in", recording(), "--out", tmp("errors.bvh")});
  QVERIFY2(run.code == 0, qPrintable(run.err));
  const QJsonObject joints = summary_of(run.out)["joints"].toObject();
  const BvhMotion input = load_motion("source_animation-boca.bvh");
  const BvhMotion out = read_bvh_file(tmp("errors.bvh").toStdString()).value();
  // Written at the file's precision: within 0.1 mm of the errors of the solver's own pose.
  for (const char* joint : {"RightHand", "RightForeArm", "RightArm", "LeftForeArm", "Head"}) {
    const double printed = joints[joint].toObject()["mean_m"].toDouble();
    const double measured = mean_distance(input, out, input.skeleton.find(joint));
    QVERIFY2(
        std::abs(printed - measured) < 1e-4,
        qPrintable(
            QString("%1: printed %2, from the files %3").arg(joint).arg(printed).arg(measured)));
    const QJsonObject stats = joints[joint].toObject();
    QVERIFY(stats["median_m"].toDouble() <= stats["p95_m"].toDouble() + 1e-12);
    QVERIFY(stats["p95_m"].toDouble() <= stats["max_m"].toDouble() + 1e-12);
  }
}

void TestCliTrack::trackers_do_better() {
  EGOREACH_REQUIRE_MOCAP();
  const CliRun plain = run_cli({"track", "--in", recording(), "--out", tmp("plain.bvh")});
  const CliRun tracked = run_cli({"track", "--in", recording(), "--out", tmp("tracked.bvh"),
                                  "--trackers", "elbows,chest,waist"});
  QVERIFY2(plain.code == 0 && tracked.code == 0, qPrintable(plain.err + tracked.err));
  const QJsonObject with = summary_of(tracked.out);
  QCOMPARE(with["trackers"].toArray().size(), 4);
  QCOMPARE(with["trackers"].toArray()[0].toString(), QString("left_elbow"));
  const auto elbow = [](const QJsonObject& s) {
    return s["targets"].toObject()["elbow"].toObject()["mean_m"].toDouble();
  };
  QVERIFY(elbow(with) < 0.5 * elbow(summary_of(plain.out)));
}

void TestCliTrack::an_off_default_grip_is_measured() {
  EGOREACH_REQUIRE_MOCAP();
  const QString hold = "0.01,0,0,10,0";  // 1 cm deeper, turned 10 degrees about the palm's normal
  const CliRun assumed =
      run_cli({"track", "--in", recording(), "--out", tmp("held.bvh"), "--grip-offset", hold});
  const CliRun measured = run_cli({"track", "--in", recording(), "--out", tmp("measured.bvh"),
                                   "--grip-offset", hold, "--calibrate-grips"});
  QVERIFY2(assumed.code == 0 && measured.code == 0, qPrintable(assumed.err + measured.err));
  const QJsonObject a = summary_of(assumed.out);
  const QJsonObject m = summary_of(measured.out);
  QVERIFY(std::abs(a["grip_offset"].toObject()["depth_m"].toDouble() - 0.01) < 1e-6);
  QVERIFY(std::abs(a["grip_offset"].toObject()["pitch_deg"].toDouble() - 10.0) < 1e-4);
  QVERIFY(!a.contains("grips"));
  // The default assumed: the wrist is off by the hold's shift, the target missed.
  const QJsonObject a_wrist = a["targets"].toObject()["wrist"].toObject();
  QVERIFY(!a_wrist["met"].toBool());
  QVERIFY(a_wrist["mean_m"].toDouble() > 0.01);
  // Measured: every target met again.
  const QJsonObject targets = m["targets"].toObject();
  for (const char* joint : {"wrist", "shoulder", "elbow"})
    QVERIFY2(targets[joint].toObject()["met"].toBool(), joint);
  const QJsonObject grips = m["grips"].toObject();
  for (const char* hand : {"LeftHand", "RightHand"}) {
    const QJsonObject g = grips[hand].toObject();
    QVERIFY2(g["wrist_error_m"].toDouble() < 0.001, hand);
    QVERIFY2(g["distal_error_deg"].toDouble() < 2.0, hand);
    // The held wrist, worked out here: the default (0.025 m behind the palm, 0.06 m up the
    // hand) seen from a grip slid 1 cm towards the fingers and turned 10 degrees about X.
    const float side = QString(hand) == "LeftHand" ? -1.0f : 1.0f;
    const glm::vec3 wrist(side * 0.025f, 0.06f + 0.01f, 0.0f);
    const glm::vec3 held =
        glm::conjugate(glm::angleAxis(glm::radians(10.0f), glm::vec3(1, 0, 0))) * wrist;
    const QJsonObject w = g["held"].toObject()["wrist_in_grip_m"].toObject();
    QVERIFY(std::abs(w["x"].toDouble() - held.x) < 1e-6);
    QVERIFY(std::abs(w["y"].toDouble() - held.y) < 1e-6);
    QVERIFY(std::abs(w["z"].toDouble() - held.z) < 1e-6);
  }
  // Without the new options the keys are the old ones.
  const CliRun plain = run_cli({"track", "--in", recording(), "--out", tmp("plain-keys.bvh")});
  const QJsonObject p = summary_of(plain.out);
  QVERIFY(!p.contains("grip_offset") && !p.contains("grips"));
}

void TestCliTrack::default_humanoid_file_without_the_fixtures() {
  // A default humanoid swaying 5 degrees at every joint from the arms-hanging rest pose.
  const QString in = tmp("humanoid.bvh");
  {
    QFile file(in);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(humanoid_bvh(90).c_str());
  }
  const CliRun run = run_cli({"track", "--in", in, "--out", tmp("humanoid-out.bvh")});
  QVERIFY2(run.code == 0, qPrintable(run.err));
  const QJsonObject summary = summary_of(run.out);
  QCOMPARE(summary["frames"].toInt(), 90);
  QCOMPARE(summary["body"].toString(), QString("proportions"));
  QVERIFY(summary["targets"].toObject()["wrist"].toObject()["met"].toBool());
  QVERIFY(read_bvh_file(tmp("humanoid-out.bvh").toStdString()));
}

void TestCliTrack::bad_input_is_a_clear_error_and_writes_nothing() {
  const QString in = tmp("bad-in.bvh");
  {
    QFile file(in);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(humanoid_bvh(10).c_str());
  }
  const QString out = tmp("kept.bvh");
  {
    QFile file(out);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("precious");
  }
  const auto refused = [&](const QStringList& args, const QString& words) {
    const CliRun run = run_cli(QStringList{"track"} + args);
    if (run.code == 0 || run.code == -1)
      return QString("exit %1").arg(run.code);
    if (!run.err.contains(words))
      return run.err;
    if (file_content(out.toStdString()) != "precious")
      return QString("the output was replaced");
    return QString();
  };
  QCOMPARE(refused({"--in", in}, "--in IN.bvh and --out OUT.bvh are required"), QString());
  QCOMPARE(
      refused({"--in", in, "--out", out, "--trackers", "elbows,knees"}, "unknown tracker 'knees'"),
      QString());
  QCOMPARE(refused({"--in", tmp("missing.bvh"), "--out", out}, "missing.bvh"), QString());
  QCOMPARE(refused({"--in", in, "--out", out, "--grip-offset", "0.01,0,0,90,0"},
                   "--grip-offset: the grip hold's pitch_deg 90 is outside +-45 degrees"),
           QString());
  QCOMPARE(refused({"--in", in, "--out", out, "--grip-offset", "0.01"}, "fewer than five fields"),
           QString());
  QCOMPARE(refused({"--in", in, "--out", out, "--units", "furlongs"}, "--units"), QString());
  QCOMPARE(refused({"--in", in, "--out", out, "--body", tmp("missing.csv")}, "missing.csv"),
           QString());
  // A file that is not BVH: the reader's error, with the file and line.
  const QString garbage = tmp("garbage.bvh");
  {
    QFile file(garbage);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 x 0\n");
  }
  QCOMPARE(refused({"--in", garbage, "--out", out}, "garbage.bvh:4"), QString());
  // A first frame with no body directions: the left forearm pointing forward.
  BvhMotion motion = parse_bvh(humanoid_bvh(5, 1.7f, 0.0, 0.0), "humanoid").value();
  Pose pose = motion.pose_at(0);
  pose.local_rotations[motion.skeleton.find("LeftLowerArm")] =
      glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
  motion.set_pose(0, pose);
  const QString pointing = tmp("pointing.bvh");
  QVERIFY(write_bvh_file(pointing.toStdString(), motion));
  QCOMPARE(refused({"--in", pointing, "--out", out}, "frame 0: the reference pose's left forearm"),
           QString());
  // The output is the input (also through another path): refused, the recording kept.
  const std::string recording = file_content(in.toStdString());
  const QString again = QFileInfo(in).absolutePath() + "/./" + QFileInfo(in).fileName();
  for (const QString& same : {in, again}) {
    const CliRun over = run_cli({"track", "--in", in, "--out", same});
    QVERIFY2(over.code > 0 && over.err.contains("is the --in file"), qPrintable(over.err));
    QVERIFY(file_content(in.toStdString()) == recording);
  }
  // The output is a folder: refused, nothing written in it.
  const QString folder = tmp("folder.bvh");
  QVERIFY(QDir().mkdir(folder));
  const CliRun run = run_cli({"track", "--in", in, "--out", folder});
  QVERIFY(run.code != 0 && run.err.contains("folder.bvh"));
  QVERIFY(QDir(folder).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).isEmpty());
}

QTEST_GUILESS_MAIN(TestCliTrack)
#include "test_cli_track.moc"
