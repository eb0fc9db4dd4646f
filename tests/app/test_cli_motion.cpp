// egoreach-cli distort and retarget end to end on the real recording (SPEC section 8).
#include <QtTest>

#include <glm/geometric.hpp>

#include "../core/support/mocap_fixtures.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/egocentric/egocentric_coordinates.h"

using namespace egoreach;
using namespace egoreach::test;

class TestCliMotion : public QObject {
  Q_OBJECT
 private slots:
  void version();
  void distort_at_zero_db_reproduces_the_input();
  void distort_amplifies_and_keeps_layout();
  void retarget_puts_the_hand_on_the_target_face();
  void distort_writes_the_same_file_on_a_cpu_without_avx2();
  void bad_input_is_a_clear_error();

 private:
  struct Run {
    int exit_code;
    QString out, err;
  };
  // Runs egoreach-cli, or `launcher` with egoreach-cli as its first argument.
  Run cli(const QStringList& args, const QString& launcher = {},
          const QStringList& launcher_args = {},
          const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment()) {
    const QString program = QString(EGOREACH_BIN_DIR) + "/egoreach-cli";
    QProcess process;
    process.setProcessEnvironment(environment);
    if (launcher.isEmpty())
      process.start(program, args);
    else
      process.start(launcher, launcher_args + QStringList{program} + args);
    process.waitForFinished(120000);
    return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
  }
  QTemporaryDir dir_;
  QString tmp(const char* name) { return dir_.filePath(name); }
};

void TestCliMotion::version() {
  const Run run = cli({"--version"});
  QCOMPARE(run.exit_code, 0);
  QVERIFY(QRegularExpression("^egoreach \\d+\\.\\d+\\.\\d+\\n$").match(run.out).hasMatch());
}

void TestCliMotion::distort_at_zero_db_reproduces_the_input() {
  EGOREACH_REQUIRE_MOCAP();
  const QString in = QString::fromStdString(mocap_path("source_animation-boca.bvh"));
  const Run run = cli({"distort", "--in", in, "--out", tmp("zero.bvh"), "--gain-db", "0"});
  QVERIFY2(run.exit_code == 0, qPrintable(run.err));
  const QJsonObject summary = QJsonDocument::fromJson(run.out.toUtf8()).object();
  QCOMPARE(summary["frames"].toInt(), 948);
  const BvhMotion input = load_motion("source_animation-boca.bvh");
  auto output = read_bvh_file(tmp("zero.bvh").toStdString());
  QVERIFY2(output.ok(), output.ok() ? "" : output.error().c_str());
  const BvhMotion& out = output.value();
  QCOMPARE(out.frame_count, input.frame_count);
  QCOMPARE(out.frame_time_s, input.frame_time_s);
  QCOMPARE(out.file_unit_to_m, input.file_unit_to_m);
  QCOMPARE(out.skeleton.joint_count(), input.skeleton.joint_count());
  for (JointIndex j = 0; j < input.skeleton.joint_count(); ++j) {
    QCOMPARE(out.skeleton.name(j), input.skeleton.name(j));
    QCOMPARE(out.skeleton.parent(j), input.skeleton.parent(j));
    QVERIFY(out.channels[j] == input.channels[j]);
  }
  float worst = 0.0f;
  for (int f = 0; f < input.frame_count; ++f) {
    const auto a = global_transforms_at(input, f), b = global_transforms_at(out, f);
    for (std::size_t j = 0; j < a.size(); ++j)
      worst = std::max(worst, glm::distance(a[j].translation_m, b[j].translation_m));
  }
  QVERIFY2(worst < 1e-4f, qPrintable(QString("worst joint error %1 m").arg(worst)));
}

void TestCliMotion::distort_amplifies_and_keeps_layout() {
  EGOREACH_REQUIRE_MOCAP();
  const QString in = QString::fromStdString(mocap_path("source_animation-boca.bvh"));
  const QString body = QString::fromStdString(mocap_path("source_surface.csv"));
  const Run run = cli({"distort", "--in", in, "--out", tmp("plus3.bvh"), "--gain-db", "3", "--body",
                       body, "--effectors", "RightHand"});
  QVERIFY2(run.exit_code == 0, qPrintable(run.err));
  const BvhMotion input = load_motion("source_animation-boca.bvh");
  const BvhMotion out = read_bvh_file(tmp("plus3.bvh").toStdString()).value();
  // Only the distorted limb's joints move: the left arm and the legs are untouched.
  const JointIndex left_hand = input.skeleton.find("LeftHand");
  const JointIndex right_hand = input.skeleton.find("RightHand");
  float right_moved = 0.0f;
  for (int f = 0; f < input.frame_count; f += 10) {
    const auto a = global_transforms_at(input, f), b = global_transforms_at(out, f);
    QVERIFY(glm::distance(a[left_hand].translation_m, b[left_hand].translation_m) < 1e-5f);
    right_moved = std::max(right_moved,
                           glm::distance(a[right_hand].translation_m, b[right_hand].translation_m));
  }
  QVERIFY(right_moved > 0.05f);
  const Run cosine = cli({"distort", "--in", in, "--out", tmp("cos.bvh"), "--function", "cosine",
                          "--strength", "0.2", "--action-range", "0.3"});
  QCOMPARE(cosine.exit_code, 0);
  QVERIFY2(cosine.err.contains("backward"), qPrintable(cosine.err));  // 0.2 > 0.3 / pi
}

void TestCliMotion::retarget_puts_the_hand_on_the_target_face() {
  EGOREACH_REQUIRE_MOCAP();
  const QString in = QString::fromStdString(mocap_path("source_animation-boca.bvh"));
  const QString target = QString::fromStdString(mocap_path("target_skeleton.bvh"));
  const Run run = cli({"retarget", "--in", in, "--target", target, "--out", tmp("retarget.bvh"),
                       "--source-body", QString::fromStdString(mocap_path("source_surface.csv")),
                       "--target-body", QString::fromStdString(mocap_path("target_surface.csv"))});
  QVERIFY2(run.exit_code == 0, qPrintable(run.err));
  const BvhMotion source = load_motion("source_animation-boca.bvh");
  const BvhMotion target_rig = load_motion("target_skeleton.bvh");
  auto output = read_bvh_file(tmp("retarget.bvh").toStdString());
  QVERIFY2(output.ok(), output.ok() ? "" : output.error().c_str());
  const BvhMotion& out = output.value();
  QCOMPARE(out.frame_count, source.frame_count);
  QCOMPARE(out.skeleton.joint_count(), target_rig.skeleton.joint_count());
  QCOMPARE(out.file_unit_to_m, target_rig.file_unit_to_m);

  // Where the source hand is at the face (nearest element a head triangle, gap < 6 cm),
  // the target's hand is at the target's face too, at a gap scaled by the bodies' sizes.
  const BodyModel source_body = load_calibrated_body(source, "source_surface.csv");
  const BodyModel target_body = load_calibrated_body(target_rig, "target_surface.csv");
  BodyState source_state(source_body), target_state(target_body);
  EgocentricCoordinates a, b;
  int face_frames = 0;
  for (int f = 0; f < source.frame_count; f += 4) {
    source_state.update(source_body, global_transforms_at(source, f));
    encode_effector(source_body, source_state, Effector::kRightHand, {}, a);
    if (a.nearest_gap_m > 0.06f ||
        source_body.element_role(a.nearest_element) != HumanoidJoint::kHead)
      continue;
    ++face_frames;
    target_state.update(target_body, global_transforms_at(out, f));
    encode_effector(target_body, target_state, Effector::kRightHand, {}, b);
    QVERIFY2(
        target_body.element_role(b.nearest_element) == HumanoidJoint::kHead,
        qPrintable(QString("frame %1: the target hand is nearest to a non-head element").arg(f)));
    QVERIFY2(b.nearest_gap_m < 0.08f,
             qPrintable(QString("frame %1: gap %2 m").arg(f).arg(b.nearest_gap_m)));
  }
  QVERIFY(face_frames > 30);
}

// The loops over the body's elements are built for AVX2 and for plain x86-64
// (core/src/simd/vector_clones.h) and must compute the same floats. distort runs natively
// and on an emulated CPU without AVX2 (qemu's Nehalem model). On an AVX2 CPU glibc's libm
// picks FMA builds of sin, atan2 and the like, which may round the last bit differently;
// the native run is told not to, so that the comparison is of EgoReach's own code.
void TestCliMotion::distort_writes_the_same_file_on_a_cpu_without_avx2() {
  EGOREACH_REQUIRE_MOCAP();
#ifndef EGOREACH_QEMU_X86_64
  QSKIP("qemu-x86_64 not found at configure time (scripts/install-dependencies.sh installs it)");
#else
  const QString in = QString::fromStdString(mocap_path("source_animation-boca.bvh"));
  const QString body = QString::fromStdString(mocap_path("source_surface.csv"));
  const QStringList args = {"--gain-db", "3",           "--body",
                            body,        "--effectors", "LeftHand,RightHand,LeftFoot,RightFoot"};
  QProcessEnvironment without_fma = QProcessEnvironment::systemEnvironment();
  without_fma.insert("GLIBC_TUNABLES", "glibc.cpu.hwcaps=-AVX2,-FMA");
  const Run native = cli(QStringList{"distort", "--in", in, "--out", tmp("native.bvh")} + args, {},
                         {}, without_fma);
  QVERIFY2(native.exit_code == 0, qPrintable(native.err));
  const Run emulated = cli(QStringList{"distort", "--in", in, "--out", tmp("sse2.bvh")} + args,
                           EGOREACH_QEMU_X86_64, {"-cpu", "Nehalem"});
  QVERIFY2(emulated.exit_code == 0, qPrintable(emulated.err));
  QFile native_file(tmp("native.bvh")), emulated_file(tmp("sse2.bvh"));
  QVERIFY(native_file.open(QIODevice::ReadOnly) && emulated_file.open(QIODevice::ReadOnly));
  const QByteArray native_bytes = native_file.readAll();
  QVERIFY(native_bytes.size() > 100000);
  QVERIFY2(native_bytes == emulated_file.readAll(),
           "the AVX2 and the SSE2 builds of the element loops wrote different motions");
#endif
}

void TestCliMotion::bad_input_is_a_clear_error() {
  const Run missing =
      cli({"distort", "--in", tmp("nope.bvh"), "--out", tmp("x.bvh"), "--gain-db", "3"});
  QVERIFY(missing.exit_code != 0);
  QVERIFY2(missing.err.contains("nope.bvh"), qPrintable(missing.err));
  QVERIFY(!QFile::exists(tmp("x.bvh")));
  const Run no_gain = cli({"distort", "--in", tmp("nope.bvh"), "--out", tmp("x.bvh")});
  QVERIFY(no_gain.exit_code != 0);
  QVERIFY(no_gain.err.contains("--gain-db"));
  const Run typo = cli({"distort", "--gain", "3"});
  QVERIFY(typo.exit_code != 0);
  QVERIFY(typo.err.contains("unknown option --gain"));
  const Run not_number = cli({"distort", "--in", "a", "--out", "b", "--gain-db", "three"});
  QVERIFY(not_number.exit_code != 0);
  QVERIFY(not_number.err.contains("three"));
  QFile truncated(tmp("truncated.bvh"));
  QVERIFY(truncated.open(QIODevice::WriteOnly));
  truncated.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n");
  truncated.close();
  const Run bad_file =
      cli({"distort", "--in", tmp("truncated.bvh"), "--out", tmp("y.bvh"), "--gain-db", "3"});
  QVERIFY(bad_file.exit_code != 0);
  QVERIFY2(bad_file.err.contains("truncated.bvh:"), qPrintable(bad_file.err));
  QVERIFY(!QFile::exists(tmp("y.bvh")));
}

QTEST_GUILESS_MAIN(TestCliMotion)
#include "test_cli_motion.moc"
