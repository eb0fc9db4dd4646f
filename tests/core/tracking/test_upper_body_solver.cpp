// The seated upper-body solver on the default humanoid, against poses whose truth is known:
// the head and both wrists land exactly where the devices put them, bones keep their lengths,
// legs keep the calibration pose, elbows and shoulders stay near the truth; trackers pin the
// elbows, shoulders and trunk; a lost device holds its part, a hand-tracking wrist replaces a
// lost controller; a wrist beyond reach draws the shoulder forward; turning the whole scene
// turns the solution; nothing is allocated per frame; rigs without a chest are refused.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../support/allocation_counter.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/tracking/upper_body_solver.h"
#include "test_rigs.h"

using namespace egoreach;
using namespace egoreach::tracking;

class TestUpperBodySolver : public QObject {
  Q_OBJECT
 private slots:
  void head_and_wrists_are_met_and_bones_kept();
  void trackers_pin_elbows_shoulders_and_trunk();
  void lost_devices_hold_their_part();
  void hand_tracking_wrist_replaces_a_lost_grip();
  void far_wrist_draws_the_shoulder();
  void turning_the_scene_turns_the_solution();
  void solving_allocates_nothing();
  void refuses_rigs_without_a_chest();
};

namespace {

struct Patient {
  Skeleton skeleton = simulation::make_default_humanoid(1.72f);
  Pose seated = simulation::make_seated_pose(skeleton);
  std::vector<RigidTransform> global = std::vector<RigidTransform>(skeleton.joint_count());

  JointIndex j(const char* name) const { return skeleton.find(name); }
  const std::vector<RigidTransform>& fk(const Pose& pose) {
    compute_global_transforms(skeleton, pose, global);
    return global;
  }
};

glm::quat random_turn(std::mt19937& rng, float max_rad) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::uniform_real_distribution<float> a(-max_rad, max_rad);
  return glm::angleAxis(a(rng), glm::normalize(glm::vec3(n(rng), n(rng), n(rng)) + 1e-4f));
}

// A seated patient reaching: the trunk sways a little, the head looks around, each arm is
// anywhere in front, the elbow bent 10 to 130 degrees, the wrist bent up to 20 degrees every
// which way. The clavicle rises with the arm by a rhythm of its own (0.2 rad per radian, not
// the solver's 0.16 and 0.07) give or take 3 degrees.
Pose random_reach(const Patient& p, std::mt19937& rng) {
  Pose pose = p.seated;
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (const char* trunk : {"Spine", "Chest", "Neck"})
    pose.local_rotations[p.j(trunk)] = random_turn(rng, 0.06f);
  pose.local_rotations[p.j("Head")] = random_turn(rng, 0.4f);
  for (const char* side : {"Left", "Right"}) {
    const std::string s(side);
    const float lateral = s == "Left" ? 1.0f : -1.0f;
    // Raise the arm forward (-pi/2 about X turns down into forward) and out to the side,
    // then twist it.
    const glm::quat raise = glm::angleAxis(-1.6f * unit(rng), glm::vec3(1, 0, 0));
    const glm::quat abduct =
        glm::angleAxis(lateral * 0.9f * (unit(rng) - 0.2f), glm::vec3(0, 0, 1));
    const glm::quat twist = glm::angleAxis(1.2f * (unit(rng) - 0.5f), glm::vec3(0, -1, 0));
    const glm::quat upper = abduct * raise * twist;
    pose.local_rotations[p.j((s + "UpperArm").c_str())] = upper;
    const float elevation = std::acos(std::clamp(-(upper * glm::vec3(0, -1, 0)).y, -1.0f, 1.0f));
    pose.local_rotations[p.j((s + "Shoulder").c_str())] =
        random_turn(rng, 0.05f) * glm::angleAxis(lateral * 0.2f * elevation, glm::vec3(0, 0, 1));
    const float flexion = 0.17f + 2.1f * unit(rng);
    pose.local_rotations[p.j((s + "LowerArm").c_str())] =
        glm::angleAxis(-flexion, glm::vec3(1, 0, 0)) *
        glm::angleAxis(1.4f * (unit(rng) - 0.5f), glm::vec3(0, -1, 0));
    pose.local_rotations[p.j((s + "Hand").c_str())] = random_turn(rng, 0.35f);
  }
  return pose;
}

// Within tolerance_m of each other; otherwise says by how much.
bool near(glm::vec3 actual, glm::vec3 expected, float tolerance_m, QString& why) {
  const float d = glm::distance(actual, expected);
  why = QString("%1 m off").arg(d);
  return d <= tolerance_m;
}

#define EXPECT_NEAR(actual, expected, tolerance_m, what) \
  do {                                                   \
    QString why_;                                        \
    QVERIFY2(near(actual, expected, tolerance_m, why_),  \
             qPrintable((what) + QString(": ") + why_)); \
  } while (false)

bool same_rotation(glm::quat a, glm::quat b, float tolerance = 1e-5f) {
  return std::abs(glm::dot(a, b)) > 1.0f - tolerance;
}

HeadsetModel nominal_mounts(const Patient& p, const HeadsetOptions& options = {}) {
  auto model = make_headset_model(p.skeleton, p.seated, options);
  if (!model)
    qFatal("%s", model.error().c_str());
  return std::move(model).value();
}

UpperBodySolver make_solver(const Patient& p, const HeadsetModel& mounts) {
  auto solver = UpperBodySolver::create(p.skeleton, p.seated, mounts);
  if (!solver)
    qFatal("%s", solver.error().c_str());
  return std::move(solver).value();
}

}  // namespace

void TestUpperBodySolver::head_and_wrists_are_met_and_bones_kept() {
  Patient p;
  const HeadsetModel mounts = nominal_mounts(p);
  UpperBodySolver solver = make_solver(p, mounts);
  std::mt19937 rng(17);
  Pose out = p.seated;
  std::vector<RigidTransform> calibration(p.skeleton.joint_count());
  compute_global_transforms(p.skeleton, p.seated, calibration);
  double elbow_sum_m = 0.0, shoulder_sum_m = 0.0;
  float elbow_worst_m = 0.0f;
  const int trials = 400;
  for (int trial = 0; trial < trials; ++trial) {
    const Pose truth = random_reach(p, rng);
    const std::vector<RigidTransform> g = p.fk(truth);
    const TrackedDevices devices = derive_tracked_devices(p.skeleton, g, mounts);
    solver.reset();  // each pose on its own: no continuity from an unrelated one
    const UpperBodyReport& report = solver.solve(devices, out);
    QVERIFY(report.head_tracked && report.wrist_tracked[kLeft] && report.wrist_tracked[kRight]);
    const std::span<const RigidTransform> s = solver.global();
    const QString at = QString("trial %1").arg(trial);
    EXPECT_NEAR(s[p.j("Head")].translation_m, g[p.j("Head")].translation_m, 2e-5f, at + " head");
    QVERIFY(same_rotation(s[p.j("Head")].rotation, g[p.j("Head")].rotation));
    for (const char* hand : {"LeftHand", "RightHand"}) {
      EXPECT_NEAR(s[p.j(hand)].translation_m, g[p.j(hand)].translation_m, 5e-5f, at + " " + hand);
      QVERIFY(same_rotation(s[p.j(hand)].rotation, g[p.j(hand)].rotation));
    }
    for (const char* elbow : {"LeftLowerArm", "RightLowerArm"}) {
      const float e = glm::distance(s[p.j(elbow)].translation_m, g[p.j(elbow)].translation_m);
      elbow_sum_m += e;
      elbow_worst_m = std::max(elbow_worst_m, e);
    }
    for (const char* shoulder : {"LeftUpperArm", "RightUpperArm"})
      shoulder_sum_m +=
          glm::distance(s[p.j(shoulder)].translation_m, g[p.j(shoulder)].translation_m);
    // Every bone keeps its length; the legs keep the calibration pose.
    for (JointIndex j = 1; j < p.skeleton.joint_count(); ++j) {
      const JointIndex parent = p.skeleton.parent(j);
      const float before =
          glm::distance(calibration[j].translation_m, calibration[parent].translation_m);
      const float after = glm::distance(s[j].translation_m, s[parent].translation_m);
      QVERIFY2(std::abs(before - after) < 1e-5f,
               qPrintable(at + " bone " + QString::fromStdString(p.skeleton.name(j))));
    }
    for (const char* leg : {"LeftUpperLeg", "LeftLowerLeg", "RightUpperLeg", "RightLowerLeg"})
      QVERIFY(same_rotation(out.local_rotations[p.j(leg)], p.seated.local_rotations[p.j(leg)]));
  }
  const double elbow_mean_m = elbow_sum_m / (2 * trials);
  const double shoulder_mean_m = shoulder_sum_m / (2 * trials);
  qInfo("random seated reaches: elbow mean %.3f m (worst %.3f m), shoulder mean %.3f m",
        elbow_mean_m, double(elbow_worst_m), shoulder_mean_m);
  // Wrists bent up to 20 degrees every which way, beyond what the rule assumes: the
  // targets still hold on average.
  QVERIFY(elbow_mean_m < 0.05);
  QVERIFY(shoulder_mean_m < 0.03);
}

void TestUpperBodySolver::trackers_pin_elbows_shoulders_and_trunk() {
  Patient p;
  HeadsetOptions options;
  options.trackers = {true, true, true, true};
  const HeadsetModel mounts = nominal_mounts(p, options);
  UpperBodySolver solver = make_solver(p, mounts);
  std::mt19937 rng(23);
  Pose out = p.seated;
  for (int trial = 0; trial < 200; ++trial) {
    Pose truth = random_reach(p, rng);
    truth.local_rotations[p.j("Hips")] = random_turn(rng, 0.1f) * truth.local_rotations[0];
    const std::vector<RigidTransform> g = p.fk(truth);
    solver.solve(derive_tracked_devices(p.skeleton, g, mounts), out);
    const std::span<const RigidTransform> s = solver.global();
    const QString at = QString("trial %1 ").arg(trial);
    for (const char* joint : {"Hips", "Chest", "LeftUpperArm", "RightUpperArm", "LeftLowerArm",
                              "RightLowerArm", "LeftHand", "RightHand"}) {
      EXPECT_NEAR(s[p.j(joint)].translation_m, g[p.j(joint)].translation_m, 1e-4f, at + joint);
    }
    QVERIFY(same_rotation(s[p.j("Hips")].rotation, g[p.j("Hips")].rotation));
    QVERIFY(same_rotation(s[p.j("Chest")].rotation, g[p.j("Chest")].rotation));
  }
}

void TestUpperBodySolver::lost_devices_hold_their_part() {
  Patient p;
  const HeadsetModel mounts = nominal_mounts(p);
  UpperBodySolver solver = make_solver(p, mounts);
  std::mt19937 rng(31);
  Pose first(p.seated), out(p.seated);
  solver.solve(derive_tracked_devices(p.skeleton, p.fk(random_reach(p, rng)), mounts), first);
  TrackedDevices devices = derive_tracked_devices(p.skeleton, p.fk(random_reach(p, rng)), mounts);
  devices.grip[kLeft].valid = false;
  devices.head.valid = false;
  const UpperBodyReport& report = solver.solve(devices, out);
  QVERIFY(!report.head_tracked && !report.wrist_tracked[kLeft] && report.wrist_tracked[kRight]);
  for (const char* held : {"Spine", "Chest", "Neck", "Head", "LeftShoulder", "LeftUpperArm",
                           "LeftLowerArm", "LeftHand"}) {
    QVERIFY2(same_rotation(out.local_rotations[p.j(held)], first.local_rotations[p.j(held)], 1e-6f),
             held);
  }
  // The tracked right wrist still lands on its grip.
  const glm::vec3 wrist_m = devices.grip[kRight].position_m +
                            devices.grip[kRight].orientation * wrist_in_grip_m({}, kRight);
  EXPECT_NEAR(solver.global()[p.j("RightHand")].translation_m, wrist_m, 5e-5f,
              QString("right wrist"));
  QVERIFY(!same_rotation(out.local_rotations[p.j("RightUpperArm")],
                         first.local_rotations[p.j("RightUpperArm")], 1e-4f));
}

void TestUpperBodySolver::hand_tracking_wrist_replaces_a_lost_grip() {
  Patient p;
  HeadsetOptions options;
  options.hand_tracking = true;
  const HeadsetModel mounts = nominal_mounts(p, options);
  UpperBodySolver solver = make_solver(p, mounts);
  std::mt19937 rng(41);
  Pose out = p.seated;
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<RigidTransform> g = p.fk(random_reach(p, rng));
    TrackedDevices devices = derive_tracked_devices(p.skeleton, g, mounts);
    devices.grip = {};  // controllers put down: only the hands are tracked
    devices.aim = {};
    const UpperBodyReport& report = solver.solve(devices, out);
    QVERIFY(report.wrist_tracked[kLeft] && report.wrist_tracked[kRight]);
    for (const char* hand : {"LeftHand", "RightHand"}) {
      EXPECT_NEAR(solver.global()[p.j(hand)].translation_m, g[p.j(hand)].translation_m, 5e-5f,
                  QString(hand));
    }
  }
}

void TestUpperBodySolver::far_wrist_draws_the_shoulder() {
  Patient p;
  const HeadsetModel mounts = nominal_mounts(p);
  UpperBodySolver solver = make_solver(p, mounts);
  // The right arm straight forward, then its grip moved 2 cm further, then 30 cm.
  Pose reach = p.seated;
  reach.local_rotations[p.j("RightUpperArm")] = glm::angleAxis(-1.5708f, glm::vec3(1, 0, 0));
  const std::vector<RigidTransform> g = p.fk(reach);
  const glm::vec3 forward(0, 0, 1);
  Pose out = p.seated;
  const auto solve_beyond = [&](float beyond_m) {
    TrackedDevices devices = derive_tracked_devices(p.skeleton, g, mounts);
    devices.grip[kRight].position_m += beyond_m * forward;
    const UpperBodyReport report = solver.solve(devices, out);
    const glm::vec3 wrist_goal = g[p.j("RightHand")].translation_m + beyond_m * forward;
    const float miss = glm::distance(solver.global()[p.j("RightHand")].translation_m, wrist_goal);
    return std::tuple{report, miss, solver.global()[p.j("RightUpperArm")].translation_m};
  };
  const auto [at_reach, at_reach_miss, shoulder_m] = solve_beyond(0.0f);
  QVERIFY(at_reach.wrist_reached[kRight] && at_reach_miss < 5e-5f);
  // 2 cm beyond: the clavicle turns forward and the wrist is reached.
  const auto [beyond, beyond_miss, drawn_m] = solve_beyond(0.02f);
  QVERIFY2(beyond.wrist_reached[kRight], qPrintable(QString("miss %1").arg(beyond_miss)));
  QVERIFY(beyond_miss < 5e-5f);
  QVERIFY2(
      glm::dot(drawn_m - shoulder_m, forward) > 0.015f,
      qPrintable(QString("shoulder forward by %1").arg(glm::dot(drawn_m - shoulder_m, forward))));
  // 30 cm beyond: out of reach, reported, the arm as far as the clavicle's limit allows.
  const auto [far, far_miss, far_shoulder_m] = solve_beyond(0.30f);
  QVERIFY(!far.wrist_reached[kRight]);
  QVERIFY(std::abs(far.wrist_miss_m[kRight] - far_miss) < 1e-4f);
  QVERIFY(far_miss > 0.2f && far_miss < 0.3f);
}

void TestUpperBodySolver::turning_the_scene_turns_the_solution() {
  // The same patient calibrated and playing facing +Z, and facing a direction 130 degrees
  // away, 2 m aside: the solutions differ by that rigid motion.
  Patient p;
  const RigidTransform turn{glm::angleAxis(glm::radians(130.0f), glm::vec3(0, 1, 0)),
                            {2.0f, 0.0f, -1.0f}};
  Pose turned_seated = p.seated;
  turned_seated.local_rotations[0] = turn.rotation * p.seated.local_rotations[0];
  turned_seated.local_translations_m[0] = turn.apply(p.seated.local_translations_m[0]);
  const HeadsetModel mounts = nominal_mounts(p);
  UpperBodySolver solver = make_solver(p, mounts);
  auto turned_solver = UpperBodySolver::create(p.skeleton, turned_seated, mounts);
  QVERIFY(turned_solver);
  std::mt19937 rng(53);
  Pose a = p.seated, b = p.seated;
  for (int trial = 0; trial < 100; ++trial) {
    Pose truth = random_reach(p, rng);
    const TrackedDevices devices = derive_tracked_devices(p.skeleton, p.fk(truth), mounts);
    truth.local_rotations[0] = turn.rotation * truth.local_rotations[0];
    truth.local_translations_m[0] = turn.apply(truth.local_translations_m[0]);
    const TrackedDevices turned = derive_tracked_devices(p.skeleton, p.fk(truth), mounts);
    solver.solve(devices, a);
    turned_solver.value().solve(turned, b);
    for (JointIndex j = 0; j < p.skeleton.joint_count(); ++j) {
      // The swivel's cost can be flat near its minimum: float rounding of the turned inputs
      // moves an elbow by up to a few millimetres, everything else by less than 0.5 mm.
      const bool elbow = j == p.j("LeftLowerArm") || j == p.j("RightLowerArm");
      EXPECT_NEAR(turned_solver.value().global()[j].translation_m,
                  turn.apply(solver.global()[j].translation_m), elbow ? 5e-3f : 5e-4f,
                  QString("trial %1 joint %2").arg(trial).arg(j));
    }
  }
}

void TestUpperBodySolver::solving_allocates_nothing() {
  Patient p;
  HeadsetOptions options;
  options.trackers = {true, false, true, false};
  const HeadsetModel mounts = nominal_mounts(p, options);
  UpperBodySolver solver = make_solver(p, mounts);
  std::mt19937 rng(61);
  std::vector<TrackedDevices> frames;
  for (int i = 0; i < 50; ++i)
    frames.push_back(derive_tracked_devices(p.skeleton, p.fk(random_reach(p, rng)), mounts));
  frames[10].grip[kRight].valid = false;
  frames[20].head.valid = false;
  Pose out = p.seated;
  solver.solve(frames[0], out);
  const long before = test::allocation_count();
  for (const TrackedDevices& devices : frames)
    solver.solve(devices, out);
  QCOMPARE(test::allocation_count() - before, 0L);
}

void TestUpperBodySolver::refuses_rigs_without_a_chest() {
  const Skeleton chestless = test::chestless_rig();
  const Pose rest = make_rest_pose(chestless);
  auto mounts = make_headset_model(chestless, rest);
  QVERIFY(mounts);
  auto solver = UpperBodySolver::create(chestless, rest, mounts.value());
  QVERIFY(!solver);
  QVERIFY2(solver.error().find("chest") != std::string::npos, solver.error().c_str());

  Patient p;
  Pose pointing = p.seated;
  pointing.local_rotations[p.j("LeftLowerArm")] = glm::angleAxis(-1.5708f, glm::vec3(1, 0, 0));
  auto bad = UpperBodySolver::create(p.skeleton, pointing, nominal_mounts(p));
  QVERIFY(!bad);
  QVERIFY2(bad.error().find("left forearm") != std::string::npos, bad.error().c_str());
}

QTEST_APPLESS_MAIN(TestUpperBodySolver)
#include "test_upper_body_solver.moc"
