// egoreach-cli encode end to end on the real recording (SPEC section 8): one JSON object per
// frame and line, with each element's world geometry, and gaps that anyone can check from
// that geometry alone, here against the double-precision definitions.
#include <QtTest>

#include <set>

#include "../core/support/distance_reference.h"
#include "../core/support/mocap_fixtures.h"

using namespace egoreach;
using namespace egoreach::test;

class TestCliEncode : public QObject {
  Q_OBJECT
 private slots:
  void frames_are_json_lines_with_checkable_gaps();
  void all_effectors_and_the_whole_recording();
  void bad_options_are_clear_errors();

 private:
  struct Run {
    int exit_code;
    QString out, err;
  };
  Run cli(const QStringList& args) {
    QProcess process;
    process.start(QString(EGOREACH_BIN_DIR) + "/egoreach-cli", args);
    process.waitForFinished(120000);
    return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
  }
};

namespace {

dvec3 vec(const QJsonValue& value) {
  const QJsonArray a = value.toArray();
  return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
}

QList<QJsonObject> json_lines(const QString& text) {
  QList<QJsonObject> lines;
  for (const QString& line : text.split('\n', Qt::SkipEmptyParts)) {
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(line.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError || !document.isObject())
      qFatal("not a JSON object: %s", qPrintable(line.left(200)));
    lines.append(document.object());
  }
  return lines;
}

}  // namespace

void TestCliEncode::frames_are_json_lines_with_checkable_gaps() {
  EGOREACH_REQUIRE_MOCAP();
  // Frames 390 to 409: the right hand at the signer's mouth.
  const Run run = cli(
      {"encode", "--in", QString::fromStdString(mocap_path("source_animation-boca.bvh")), "--body",
       QString::fromStdString(mocap_path("source_surface.csv")), "--frames", "390:410"});
  QCOMPARE(run.exit_code, 0);
  const QList<QJsonObject> frames = json_lines(run.out);
  QCOMPARE(frames.size(), 20);
  double nearest_right_hand_m = INFINITY;
  for (int f = 0; f < frames.size(); ++f) {
    QCOMPARE(frames[f]["frame"].toInt(), 390 + f);
    const QJsonObject effectors = frames[f]["effectors"].toObject();
    QCOMPARE(effectors.keys(), (QStringList{"LeftHand", "RightHand"}));  // sorted by QJsonObject
    for (const QString& name : effectors.keys()) {
      const QJsonObject effector = effectors[name].toObject();
      const QJsonArray axis = effector["axis"].toArray();
      const dvec3 base = vec(axis[0]), tip = vec(axis[1]);
      const double radius = effector["radius"].toDouble();
      QVERIFY(radius > 0.005 && radius < 0.05);
      const QJsonArray elements = effector["elements"].toArray();
      QCOMPARE(elements.size(), 45);  // 37 triangles, 8 capsules
      std::set<QString> ids;
      double weight_sum = 0.0, nearest_m = INFINITY;
      const QString own_upper = name == "RightHand" ? "RightUpperArm" : "LeftUpperArm";
      const QString own_lower = name == "RightHand" ? "RightLowerArm" : "LeftLowerArm";
      for (const QJsonValue& value : elements) {
        const QJsonObject element = value.toObject();
        const QString id = element["id"].toString();
        ids.insert(id);
        const QJsonArray points = element["points"].toArray();
        double reference;
        if (element["kind"] == "triangle") {
          QCOMPARE(points.size(), 3);
          const Triangle triangle{vec(points[0]), vec(points[1]), vec(points[2]),
                                  vec(element["inside_depth_m"])};
          // The normal printed is the outward one of the printed corners.
          QVERIFY(glm::distance(vec(element["normal"]), outward_normal(triangle)) < 1e-5);
          reference = reference_signed_distance(triangle, base, tip - base) - radius;
        } else {
          QCOMPARE(element["kind"].toString(), QString("capsule"));
          QCOMPARE(points.size(), 2);
          const dvec3 start = vec(points[0]), end = vec(points[1]);
          reference = segment_segment_distance(base, tip - base, start, end - start) -
                      element["radius"].toDouble() - radius;
        }
        const double gap = element["gap_m"].toDouble();
        QVERIFY2(std::abs(gap - reference) < 1e-5,
                 qPrintable(QString("frame %1 %2 %3: gap %4, from its geometry %5")
                                .arg(390 + f)
                                .arg(name, id)
                                .arg(gap)
                                .arg(reference)));
        const double weight = element["weight"].toDouble();
        QVERIFY(weight >= 0.0 && weight <= 1.0);
        if (id == own_upper || id == own_lower) {
          QCOMPARE(weight, 0.0);  // the effector's own limb
        } else {
          nearest_m = std::min(nearest_m, gap);
        }
        weight_sum += weight;
      }
      QCOMPARE(int(ids.size()), 45);
      QVERIFY(std::abs(weight_sum - 1.0) < 1e-5);
      QCOMPARE(effector["contact"].toBool(), nearest_m < 0.01);
      if (name == "RightHand")
        nearest_right_hand_m = std::min(nearest_right_hand_m, nearest_m);
    }
  }
  // The hand hovers a few centimetres from the face here.
  QVERIFY2(nearest_right_hand_m < 0.08, qPrintable(QString::number(nearest_right_hand_m)));
}

void TestCliEncode::all_effectors_and_the_whole_recording() {
  EGOREACH_REQUIRE_MOCAP();
  const Run run =
      cli({"encode", "--in", QString::fromStdString(mocap_path("source_animation-boca.bvh")),
           "--effectors", "all", "--frames", "940:"});
  QCOMPARE(run.exit_code, 0);
  const QList<QJsonObject> frames = json_lines(run.out);
  QCOMPARE(frames.size(), 8);  // 948 frames
  QCOMPARE(frames.last()["frame"].toInt(), 947);
  QCOMPARE(frames.last()["effectors"].toObject().size(), 4);
}

void TestCliEncode::bad_options_are_clear_errors() {
  EGOREACH_REQUIRE_MOCAP();
  const QString in = QString::fromStdString(mocap_path("source_animation-boca.bvh"));
  for (const char* frames : {"10:5", "a:b", "5", "0:5000", "-3:4"}) {
    const Run run = cli({"encode", "--in", in, "--frames", frames});
    QVERIFY(run.exit_code != 0);
    QVERIFY2(run.err.contains("--frames"), qPrintable(run.err));
    QVERIFY(run.out.isEmpty());
  }
  const Run no_input = cli({"encode"});
  QVERIFY(no_input.exit_code != 0);
  QVERIFY(no_input.err.contains("--in"));
  const Run missing = cli({"encode", "--in", "/nonexistent/motion.bvh"});
  QVERIFY(missing.exit_code != 0);
  QVERIFY(missing.err.contains("/nonexistent/motion.bvh"));
  const Run exponent = cli({"encode", "--in", in, "--proximity-exponent", "-1"});
  QVERIFY(exponent.exit_code != 0);
  QVERIFY(exponent.err.contains("--proximity-exponent"));
}

QTEST_GUILESS_MAIN(TestCliEncode)
#include "test_cli_encode.moc"
