// The controller-to-wrist offset measured from the two grip movements (grip_offset.h), against
// the hold that made the samples: over the whole grid of off-default holds (depth +-2 cm,
// lateral +-1.5 cm, roll, pitch and yaw +-20 degrees) the wrist within 0.1 mm and the axes
// within a tenth of a degree of the truth, which is computed two independent ways (from the hold's
// transform and from the worn mount); with a few millimetres and a degree of jitter on
// every sample, within 4 mm and 3 degrees; an affected arm that moves little still measures.
// The default hold round-trips through mount_grips to make_headset_model's mounts. Movements
// that cannot determine the offset are refused naming the movement and the hand; hold texts
// are parsed or refused by field.
#include <QtTest>

#include <random>

#include <glm/geometric.hpp>

#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/tracking/calibration_postures.h"
#include "egoreach/core/tracking/grip_offset.h"

using namespace egoreach;
using namespace egoreach::tracking;

class TestGripOffset : public QObject {
  Q_OBJECT
 private slots:
  void default_hold_round_trips_to_the_mounts();
  void every_hold_of_the_grid_is_measured();
  void jitter_leaves_the_estimate_within_tolerance();
  void an_arm_that_moves_little_still_measures();
  void movements_that_cannot_determine_it_are_refused();
  void hold_texts_are_parsed_by_field();
};

namespace {

constexpr float kPi = 3.14159265f;

struct Patient {
  Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  Pose seated = simulation::make_seated_pose(skeleton);
  HeadsetModel nominal = make_headset_model(skeleton, seated).value();
};

struct Movements {
  std::vector<TrackedDevices> turn;
  std::vector<TrackedDevices> bend;
};

Movements perform(const Patient& p, const GripHold& hold, const PostureMotion& motion = {}) {
  HeadsetModel worn = p.nominal;
  hold_grips(hold, worn);
  auto performer = PosturePerformer::create(p.skeleton, p.seated, worn, motion);
  if (!performer)
    qFatal("%s", performer.error().c_str());
  Movements m;
  m.turn = performer.value().perform(CalibrationPosture::kTurnWrists, 180, 90.0).value();
  m.bend = performer.value().perform(CalibrationPosture::kBendElbows, 225, 90.0).value();
  return m;
}

Result<GripOffset> measure(const Movements& m, int side) {
  return measure_grip_offset(grip_samples(m.turn, side), grip_samples(m.bend, side), side);
}

float angle_deg(glm::vec3 a, glm::vec3 b) {
  return glm::degrees(
      std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

// The largest of the position error (metres) and the axes' angle errors (degrees).
struct Miss {
  float wrist_m = 0.0f;
  float axes_deg = 0.0f;

  void widen(const Miss& other) {
    wrist_m = std::max(wrist_m, other.wrist_m);
    axes_deg = std::max(axes_deg, other.axes_deg);
  }
};

Miss miss_of(const GripOffset& measured, const GripOffset& truth) {
  return {
      glm::distance(measured.wrist_in_grip_m, truth.wrist_in_grip_m),
      std::max({angle_deg(measured.distal, truth.distal), angle_deg(measured.radial, truth.radial),
                angle_deg(measured.palmar, truth.palmar)})};
}

void add_jitter(std::vector<TrackedDevices>& samples, std::mt19937& rng, float position_m,
                float angle_rad) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (TrackedDevices& d : samples) {
    for (DevicePose& grip : d.grip) {
      grip.position_m += position_m * glm::vec3(n(rng), n(rng), n(rng));
      const glm::vec3 axis = glm::normalize(glm::vec3(n(rng), n(rng), n(rng)));
      grip.orientation =
          glm::normalize(glm::angleAxis(angle_rad * n(rng), axis) * grip.orientation);
    }
  }
}

}  // namespace

void TestGripOffset::default_hold_round_trips_to_the_mounts() {
  const Patient p;
  for (const int side : {kLeft, kRight}) {
    const GripOffset nominal = nominal_grip_offset({}, side);
    // The wrist (the Hand joint's origin) in the default grip's frame, from the mount.
    const glm::vec3 wrist = p.nominal.grip[side].in_joint.apply_inverse(glm::vec3(0.0f));
    QVERIFY(glm::distance(wrist, nominal.wrist_in_grip_m) < 1e-5f);
    // Right-handed on the left, mirrored on the right.
    const float handed = glm::dot(glm::cross(nominal.distal, nominal.radial), nominal.palmar);
    QCOMPARE(handed, side == kLeft ? 1.0f : -1.0f);
  }
  HeadsetModel remounted = p.nominal;
  QVERIFY(mount_grips(p.skeleton, p.seated,
                      {nominal_grip_offset({}, kLeft), nominal_grip_offset({}, kRight)},
                      remounted));
  for (const int side : {kLeft, kRight}) {
    const RigidTransform& a = p.nominal.grip[side].in_joint;
    const RigidTransform& b = remounted.grip[side].in_joint;
    QCOMPARE(remounted.grip[side].joint, p.nominal.grip[side].joint);
    QVERIFY(glm::distance(a.translation_m, b.translation_m) < 1e-5f);
    QVERIFY(std::abs(glm::dot(a.rotation, b.rotation)) > 1.0f - 1e-6f);
  }
}

void TestGripOffset::every_hold_of_the_grid_is_measured() {
  const Patient p;
  const float deg = kPi / 180.0f;
  Miss worst;
  int holds = 0;
  for (const float depth : {-0.02f, 0.0f, 0.02f}) {
    for (const float lateral : {-0.015f, 0.0f, 0.015f}) {
      for (const float roll : {-20.0f, 0.0f, 20.0f}) {
        for (const float pitch : {-20.0f, 0.0f, 20.0f}) {
          for (const float yaw : {-20.0f, 0.0f, 20.0f}) {
            const GripHold hold{depth, lateral, roll * deg, pitch * deg, yaw * deg};
            const Movements m = perform(p, hold);
            HeadsetModel worn = p.nominal;
            hold_grips(hold, worn);
            for (const int side : {kLeft, kRight}) {
              auto measured = measure(m, side);
              QVERIFY2(measured, measured ? "" : measured.error().c_str());
              const GripOffset truth = held_grip_offset(nominal_grip_offset({}, side), hold);
              // The same truth from the worn mount: the wrist is the Hand joint's origin.
              QVERIFY(glm::distance(worn.grip[side].in_joint.apply_inverse(glm::vec3(0.0f)),
                                    truth.wrist_in_grip_m) < 1e-5f);
              const Miss miss = miss_of(measured.value(), truth);
              QVERIFY2(miss.wrist_m < 1e-4f && miss.axes_deg < 0.1f,
                       qPrintable(QString("hold %1 %2 %3 %4 %5, side %6: %7 m, %8 degrees")
                                      .arg(depth)
                                      .arg(lateral)
                                      .arg(roll)
                                      .arg(pitch)
                                      .arg(yaw)
                                      .arg(side)
                                      .arg(miss.wrist_m)
                                      .arg(miss.axes_deg)));
              worst.widen(miss);
            }
            ++holds;
          }
        }
      }
    }
  }
  QCOMPARE(holds, 243);
  qInfo("%d holds, worst miss: wrist %.5f m, axes %.3f degrees", holds, double(worst.wrist_m),
        double(worst.axes_deg));
}

void TestGripOffset::jitter_leaves_the_estimate_within_tolerance() {
  const Patient p;
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const float deg = kPi / 180.0f;
  Miss worst;
  for (int trial = 0; trial < 24; ++trial) {
    const GripHold hold{0.02f * u(rng), 0.015f * u(rng), 20.0f * deg * u(rng), 20.0f * deg * u(rng),
                        20.0f * deg * u(rng)};
    Movements m = perform(p, hold);
    add_jitter(m.turn, rng, 0.003f, 1.0f * deg);
    add_jitter(m.bend, rng, 0.003f, 1.0f * deg);
    for (const int side : {kLeft, kRight}) {
      auto measured = measure(m, side);
      QVERIFY2(measured, measured ? "" : measured.error().c_str());
      const Miss miss =
          miss_of(measured.value(), held_grip_offset(nominal_grip_offset({}, side), hold));
      QVERIFY2(miss.wrist_m < 0.004f && miss.axes_deg < 3.0f,
               qPrintable(QString("trial %1 side %2: %3 m, %4 degrees")
                              .arg(trial)
                              .arg(side)
                              .arg(miss.wrist_m)
                              .arg(miss.axes_deg)));
      worst.widen(miss);
    }
  }
  qInfo("3 mm and 1 degree of jitter: worst miss wrist %.4f m, axes %.2f degrees",
        double(worst.wrist_m), double(worst.axes_deg));
}

void TestGripOffset::an_arm_that_moves_little_still_measures() {
  const Patient p;
  PostureMotion little;
  little.wrist_flexion_rad = 8.0f * kPi / 180.0f;
  little.wrist_deviation_rad = 8.0f * kPi / 180.0f;
  little.elbow_bend_rad = 25.0f * kPi / 180.0f;
  const GripHold hold{0.01f, -0.01f, 0.1f, -0.15f, 0.2f};
  Movements m = perform(p, hold, little);
  std::mt19937 rng(5);
  add_jitter(m.turn, rng, 0.001f, 0.3f * kPi / 180.0f);
  add_jitter(m.bend, rng, 0.001f, 0.3f * kPi / 180.0f);
  for (const int side : {kLeft, kRight}) {
    auto measured = measure(m, side);
    QVERIFY2(measured, measured ? "" : measured.error().c_str());
    const Miss miss =
        miss_of(measured.value(), held_grip_offset(nominal_grip_offset({}, side), hold));
    qInfo(
        "8-degree wrist circles, a 25-degree elbow bend, 1 mm jitter: side %d off by %.4f m, "
        "%.2f degrees",
        side, double(miss.wrist_m), double(miss.axes_deg));
    QVERIFY(miss.wrist_m < 0.005f && miss.axes_deg < 3.0f);
  }
}

void TestGripOffset::movements_that_cannot_determine_it_are_refused() {
  const Patient p;
  const Movements good = perform(p, {});
  const auto refused = [](std::span<const DevicePose> turn, std::span<const DevicePose> bend,
                          int side, const char* words) {
    auto result = measure_grip_offset(turn, bend, side);
    if (result)
      return QString("accepted");
    return QString::fromStdString(result.error()).contains(words)
               ? QString()
               : QString::fromStdString(result.error());
  };
  const std::vector<DevicePose> turn = grip_samples(good.turn, kLeft);
  const std::vector<DevicePose> bend = grip_samples(good.bend, kLeft);
  QCOMPARE(refused(turn, bend, kLeft, "x"), QString("accepted"));
  // A wrist bent about one axis only: the wrist is free along it.
  PostureMotion one_axis;
  one_axis.wrist_deviation_rad = 0.0f;
  const Movements flat = perform(p, {}, one_axis);
  QCOMPARE(refused(grip_samples(flat.turn, kLeft), bend, kLeft,
                   "calibration, turn the wrists: the left hand turned 0 degrees about its "
                   "least-turned axis"),
           QString());
  // A hand that did not move at all, in either movement.
  const std::vector<DevicePose> still(40, turn.front());
  QCOMPARE(refused(still, bend, kLeft, "turn the wrists: the left hand turned 0 degrees"),
           QString());
  QCOMPARE(refused(turn, still, kLeft, "bend the elbows: the left hand bent the elbow 0 degrees"),
           QString());
  // The forearm moved with the hand: no fixed wrist.
  std::vector<DevicePose> drifting = turn;
  for (std::size_t i = 0; i < drifting.size(); ++i)
    drifting[i].position_m.x += 0.001f * static_cast<float>(i);
  QCOMPARE(refused(drifting, bend, kLeft, "keep the forearm still"), QString());
  // The upper arm swung with the elbow.
  std::vector<DevicePose> swinging = bend;
  for (std::size_t i = 0; i < swinging.size(); ++i)
    swinging[i].position_m.z += 0.0008f * static_cast<float>(i);
  QCOMPARE(refused(turn, swinging, kLeft, "keep the upper arm still"), QString());
  // Lost controllers.
  std::vector<DevicePose> lost = grip_samples(good.turn, kRight);
  for (std::size_t i = 5; i < lost.size(); ++i)
    lost[i].valid = false;
  QCOMPARE(refused(lost, grip_samples(good.bend, kRight), kRight,
                   "turn the wrists: the right hand was tracked in 5 samples"),
           QString());
  QCOMPARE(refused(grip_samples(good.turn, kRight), {}, kRight,
                   "bend the elbows: the right hand was tracked in 0 samples"),
           QString());
  // The controller turned about a point far from any wrist (held at arm's length by a
  // strap, say): the turn's samples of a point 30 cm out.
  std::vector<DevicePose> far = turn;
  for (DevicePose& pose : far)
    pose.position_m += pose.orientation * glm::vec3(0.0f, -0.3f, 0.0f);
  QCOMPARE(refused(far, bend, kLeft, "from the controller, not a wrist"), QString());
}

void TestGripOffset::hold_texts_are_parsed_by_field() {
  auto hold = parse_grip_hold("0.01,-0.005,0,10,-20");
  QVERIFY2(hold, hold ? "" : hold.error().c_str());
  QCOMPARE(hold.value().depth_m, 0.01f);
  QCOMPARE(hold.value().lateral_m, -0.005f);
  QCOMPARE(hold.value().roll_rad, 0.0f);
  QVERIFY(std::abs(hold.value().pitch_rad - 10.0f * kPi / 180.0f) < 1e-6f);
  QVERIFY(std::abs(hold.value().yaw_rad + 20.0f * kPi / 180.0f) < 1e-6f);
  // The transform: slid towards the fingers (-Y) and the thumb (-Z), then turned.
  const RigidTransform t = grip_hold_transform({0.01f, 0.02f, 0.0f, 0.0f, 0.0f});
  QVERIFY(glm::distance(t.translation_m, glm::vec3(0.0f, -0.01f, -0.02f)) < 1e-7f);
  const RigidTransform r = grip_hold_transform({0.0f, 0.0f, 0.0f, kPi / 2.0f, 0.0f});
  QVERIFY(glm::distance(r.rotation * glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)) < 1e-6f);
  for (const auto& [text, words] : {std::pair{"0.01,0,0,10", "fewer than five fields"},
                                    std::pair{"0.01,0,0,10,x", "yaw_deg 'x' is not a number"},
                                    std::pair{"0.01,0,0,10,1,2", "yaw_deg '1,2' is not a number"},
                                    std::pair{"0.1,0,0,0,0", "depth_m 0.1 is outside +-0.05 m"},
                                    std::pair{"0,0,50,0,0", "roll_deg 50 is outside +-45 degrees"},
                                    std::pair{"", "fewer than five fields"},
                                    std::pair{"0,,0,0,0", "lateral_m '' is not a number"}}) {
    auto bad = parse_grip_hold(text);
    QVERIFY2(!bad, text);
    QVERIFY2(QString::fromStdString(bad.error()).contains(words), bad.error().c_str());
  }
}

QTEST_APPLESS_MAIN(TestGripOffset)
#include "test_grip_offset.moc"
