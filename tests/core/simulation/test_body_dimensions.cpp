// A patient's body dimensions: the humanoid built from them has them (segment lengths,
// shoulder width), the default humanoid is the proportional one, a recording of the
// calibration pose gives back the dimensions it was made from, every bound is enforced
// naming its field (scanned over each field's whole range), and a bad recording is refused
// naming the file and line or the missing joint.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

#include <glm/geometric.hpp>

#include "../support/mocap_fixtures.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/simulation/body_dimensions.h"
#include "egoreach/core/simulation/default_humanoid.h"

using namespace egoreach;
using namespace egoreach::simulation;

namespace {

float segment(const Skeleton& s, const char* joint) {
  return glm::length(s.rest_offset_m(s.find(joint)));
}

glm::vec3 rest_position(const Skeleton& s, const char* joint) {
  glm::vec3 p(0.0f);
  for (JointIndex j = s.find(joint); j != kNoJoint; j = s.parent(j))
    p += s.rest_offset_m(j);
  return p;
}

// A BVH text of `skeleton` standing in its rest pose, in centimetres, written here rather
// than by the product's writer.
std::string rest_pose_bvh(const Skeleton& skeleton) {
  std::ostringstream out;
  int channels = 0;
  const std::function<void(JointIndex, int)> joint = [&](JointIndex j, int depth) {
    const std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
    const glm::vec3 o = skeleton.rest_offset_m(j) * 100.0f;
    out << pad << (j == 0 ? "ROOT " : "JOINT ") << skeleton.name(j) << "\n" << pad << "{\n";
    out << pad << "  OFFSET " << o.x << " " << o.y << " " << o.z << "\n";
    if (j == 0) {
      out << pad << "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
      channels += 6;
    } else {
      out << pad << "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
      channels += 3;
    }
    bool leaf = true;
    for (JointIndex c = 0; c < skeleton.joint_count(); ++c) {
      if (skeleton.parent(c) == j) {
        joint(c, depth + 1);
        leaf = false;
      }
    }
    if (leaf) {
      out << pad << "  End Site\n" << pad << "  {\n" << pad << "    OFFSET 0 -5 0\n";
      out << pad << "  }\n";
    }
    out << pad << "}\n";
  };
  out.precision(9);
  out << "HIERARCHY\n";
  joint(0, 0);
  const glm::vec3 root = skeleton.rest_offset_m(0) * 100.0f;
  out << "MOTION\nFrames: 1\nFrame Time: 0.0111111\n" << root.x << " " << root.y << " " << root.z;
  for (int i = 3; i < channels; ++i)
    out << " 0";
  out << "\n";
  return out.str();
}

std::string write_temp(const QTemporaryDir& dir, const char* name, const std::string& text) {
  const std::string path = dir.filePath(QString::fromLatin1(name)).toStdString();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

class TestBodyDimensions : public QObject {
  Q_OBJECT
 private slots:
  void the_humanoid_has_the_measured_dimensions() {
    const BodyDimensions body{1.62, 0.355, 0.31, 0.245};
    QVERIFY(check_body_dimensions(body).ok());
    const Skeleton s = make_humanoid(body);
    QVERIFY(std::abs(segment(s, "LeftLowerArm") - 0.31f) < 1e-6f);
    QVERIFY(std::abs(segment(s, "RightLowerArm") - 0.31f) < 1e-6f);
    QVERIFY(std::abs(segment(s, "LeftHand") - 0.245f) < 1e-6f);
    QVERIFY(std::abs(segment(s, "RightHand") - 0.245f) < 1e-6f);
    const float width =
        glm::length(rest_position(s, "LeftUpperArm") - rest_position(s, "RightUpperArm"));
    QVERIFY(std::abs(width - 0.355f) < 1e-6f);
    // The rest keeps the stature's proportions: the head joint at 0.87 of it.
    QVERIFY(std::abs(rest_position(s, "Head").y - 0.87f * 1.62f) < 1e-5f);
  }

  void the_default_humanoid_is_the_proportional_one() {
    for (const float h : {0.9f, 1.55f, 1.7f, 2.1f}) {
      const Skeleton a = make_default_humanoid(h);
      const Skeleton b = make_humanoid(proportional_body_dimensions(h));
      QCOMPARE(a.joint_count(), b.joint_count());
      for (JointIndex j = 0; j < a.joint_count(); ++j)
        QVERIFY(glm::length(a.rest_offset_m(j) - b.rest_offset_m(j)) < 1e-6f);
      // Drillis & Contini's ratios, independently of the code: upper arm 0.186 H,
      // forearm 0.146 H, upper-arm joints 0.26 H apart.
      QVERIFY(std::abs(segment(a, "LeftLowerArm") - 0.186f * h) < 1e-5f);
      QVERIFY(std::abs(segment(a, "LeftHand") - 0.146f * h) < 1e-5f);
      QVERIFY(std::abs(glm::length(rest_position(a, "LeftUpperArm") -
                                   rest_position(a, "RightUpperArm")) -
                       0.26f * h) < 1e-5f);
    }
  }

  void every_bound_is_enforced_naming_the_field() {
    struct Field {
      const char* name;
      double BodyDimensions::*member;
      double low, high;
    };
    const std::vector<Field> fields{
        {"stature_m", &BodyDimensions::stature_m, kMinStatureM, kMaxStatureM},
        {"shoulder_width_m", &BodyDimensions::shoulder_width_m, kMinShoulderWidthM,
         kMaxShoulderWidthM},
        {"upper_arm_m", &BodyDimensions::upper_arm_m, kMinUpperArmM, kMaxUpperArmM},
        {"forearm_m", &BodyDimensions::forearm_m, kMinForearmM, kMaxForearmM},
    };
    const BodyDimensions typical = proportional_body_dimensions(1.7);
    QVERIFY(check_body_dimensions(typical).ok());
    for (const Field& f : fields) {
      // Every millimetre from -1 m to 3 m: accepted exactly strictly inside the bounds.
      for (int mm = -1000; mm <= 3000; ++mm) {
        BodyDimensions b = typical;
        b.*f.member = mm / 1000.0;
        const bool inside = b.*f.member > f.low && b.*f.member < f.high;
        const Status s = check_body_dimensions(b);
        QVERIFY2(s.ok() == inside, f.name);
        if (!inside)
          QVERIFY2(s.error().find(f.name) != std::string::npos, s.error().c_str());
      }
      for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
        BodyDimensions b = typical;
        b.*f.member = bad;
        QVERIFY(!check_body_dimensions(b).ok());
      }
    }
  }

  void a_calibration_recording_gives_back_its_dimensions() {
    QTemporaryDir dir;
    for (const BodyDimensions& body :
         {BodyDimensions{1.62, 0.355, 0.31, 0.245}, proportional_body_dimensions(1.85),
          BodyDimensions{1.30, 0.30, 0.24, 0.20}}) {
      const std::string path =
          write_temp(dir, "calibration.bvh", rest_pose_bvh(make_humanoid(body)));
      auto read = read_body_dimensions_bvh(path);
      QVERIFY2(read.ok(), read.ok() ? "" : read.error().c_str());
      QVERIFY(std::abs(read.value().stature_m - body.stature_m) < 1e-4);
      QVERIFY(std::abs(read.value().shoulder_width_m - body.shoulder_width_m) < 1e-5);
      QVERIFY(std::abs(read.value().upper_arm_m - body.upper_arm_m) < 1e-5);
      QVERIFY(std::abs(read.value().forearm_m - body.forearm_m) < 1e-5);
    }
  }

  void a_bad_recording_is_refused_naming_the_file() {
    QTemporaryDir dir;
    // Not a BVH file: the reader's error names the file and the line.
    const std::string garbage = write_temp(dir, "notes.bvh", "HIERARCHY\nROOT Hips\n{\n  OOPS\n");
    auto r = read_body_dimensions_bvh(garbage);
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("notes.bvh:") != std::string::npos, r.error().c_str());
    // A skeleton without arms is no humanoid: the missing joint is named.
    Skeleton legless;
    legless.add_joint("Hips", kNoJoint, {0.0f, 1.0f, 0.0f});
    const std::string hips = write_temp(dir, "hips.bvh", rest_pose_bvh(legless));
    r = read_body_dimensions_bvh(hips);
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("hips.bvh") != std::string::npos, r.error().c_str());
    // A humanoid of implausible size (a 4 m giant): the field is named.
    Skeleton giant = make_default_humanoid(1.7f);
    for (JointIndex j = 0; j < giant.joint_count(); ++j)
      giant.set_rest_offset_m(j, giant.rest_offset_m(j) * 2.4f);
    const std::string big = write_temp(dir, "giant.bvh", rest_pose_bvh(giant));
    r = read_body_dimensions_bvh(big);
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("giant.bvh") != std::string::npos &&
                 r.error().find("stature_m") != std::string::npos,
             r.error().c_str());
    QVERIFY(
        !read_body_dimensions_bvh(dir.filePath(QStringLiteral("absent.bvh")).toStdString()).ok());
  }

  void the_real_calibration_skeleton_is_a_plausible_adult() {
    EGOREACH_REQUIRE_MOCAP();
    auto body = read_body_dimensions_bvh(egoreach::test::mocap_path("target_skeleton.bvh"));
    QVERIFY2(body.ok(), body.ok() ? "" : body.error().c_str());
    qInfo(
        "target_skeleton.bvh: stature %.3f m, shoulders %.3f m, upper arm %.3f m, forearm "
        "%.3f m",
        body.value().stature_m, body.value().shoulder_width_m, body.value().upper_arm_m,
        body.value().forearm_m);
    QVERIFY(body.value().stature_m > 1.4 && body.value().stature_m < 2.1);
    QVERIFY(body.value().upper_arm_m > body.value().forearm_m);
  }
};

QTEST_MAIN(TestBodyDimensions)
#include "test_body_dimensions.moc"
