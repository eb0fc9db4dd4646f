// The headset client's input (xr/headset_input.h) in headless sessions on the simulated
// runtime replaying the real recording (EGOREACH_SIMXR_MOTION): each frame is matched to the
// recording's frame the runtime replayed (its grips, derived here with the same mounts), so
// the reconstructed body is compared with the recorded one. With the runtime's elbow
// trackers the reconstructed elbows are closer to the recorded ones than without: the
// trackers reach the solver. The trackers and the hand-tracking joints arrive where the
// recording puts them, with their radii.
#include <QtTest>

#include <cstdlib>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/skeleton/humanoid.h"
#include "egoreach/core/tracking/headset_model.h"
#include "mocap_fixtures.h"
#include "render/question_panel.h"
#include "xr/headset_input.h"
#include "xr/headset_session.h"

using namespace egoreach;

namespace {

constexpr const char* kRecording = "source_animation-boca.bvh";
// The recorded subject's stature (the rig's head end site 1.71 m above its soles): the
// client's patient is the default humanoid at that height, whose proportions differ from the
// subject's by a few centimetres, so neither reconstruction meets the recorded elbows.
constexpr float kStatureM = 1.70f;

// What one headless session on the replay gave, frame by frame.
struct Played {
  std::vector<int> frames;  // the recording's frame replayed; -1 when no frame matched
  std::vector<tracking::TrackedDevices> devices;
  std::vector<std::array<glm::vec3, tracking::kHandCount>> elbows_m;  // reconstructed
  std::string description;
};

// The mean distance of the reconstructed elbows (both arms) from the recorded ones, over
// the frames matched.
double mean_elbow_error_m(const Played& played,
                          const std::vector<std::array<glm::vec3, 2>>& recorded) {
  double sum_m = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < played.frames.size(); ++i) {
    if (played.frames[i] < 0)
      continue;
    for (int side = 0; side < 2; ++side) {
      sum_m += glm::distance(
          played.elbows_m[i][static_cast<std::size_t>(side)],
          recorded[static_cast<std::size_t>(played.frames[i])][static_cast<std::size_t>(side)]);
      ++n;
    }
  }
  return n > 0 ? sum_m / n : std::numeric_limits<double>::infinity();
}

}  // namespace

class TestHeadsetInput : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void elbow_trackers_bring_the_elbows_closer();
  void hand_joints_arrive_as_recorded();

 private:
  // Plays `frames` frames with the runtime's settings `extra` (name, value).
  Played play(const std::vector<std::pair<const char*, const char*>>& extra, int frames);
  // The recording's devices for every frame, with every optional device worn.
  void derive_recording();

  std::optional<BvhMotion> motion_;
  std::vector<tracking::TrackedDevices> recorded_;
  std::vector<std::array<glm::vec3, tracking::kHandCount>> recorded_elbows_m_;
};

void TestHeadsetInput::initTestCase() {
  EGOREACH_REQUIRE_MOCAP();
  motion_ = test::load_motion(kRecording);
  derive_recording();
}

void TestHeadsetInput::derive_recording() {
  const Skeleton& skeleton = motion_->skeleton;
  // The runtime reads the mounts in the first frame, as here (games/simxr/src/pose_source.cpp).
  tracking::HeadsetOptions options;
  options.trackers.fill(true);
  options.hand_tracking = true;
  auto model = tracking::make_headset_model(skeleton, motion_->pose_at(0), options);
  QVERIFY2(model.ok(), model.ok() ? "" : model.error().c_str());
  auto humanoid = map_humanoid(skeleton);
  QVERIFY(humanoid.ok());
  const std::array<JointIndex, 2> elbows = {humanoid.value()[HumanoidJoint::kLeftLowerArm],
                                            humanoid.value()[HumanoidJoint::kRightLowerArm]};
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  Pose pose = motion_->pose_at(0);
  for (int f = 0; f < motion_->frame_count; ++f) {
    motion_->pose_at(f, pose);
    compute_global_transforms(skeleton, pose, global);
    recorded_.push_back(tracking::derive_tracked_devices(skeleton, global, model.value()));
    recorded_elbows_m_.push_back({global[static_cast<std::size_t>(elbows[0])].translation_m,
                                  global[static_cast<std::size_t>(elbows[1])].translation_m});
  }
}

Played TestHeadsetInput::play(const std::vector<std::pair<const char*, const char*>>& extra,
                              int frames) {
  const std::vector<std::pair<const char*, std::string>> settings = {
      {"XR_RUNTIME_JSON", EGOREACH_SIMXR_MANIFEST},
      {"EGOREACH_SIMXR_MOTION", test::mocap_path(kRecording)},
      {"EGOREACH_SIMXR_TRACKERS", ""},
      {"EGOREACH_SIMXR_HAND_TRACKING", "0"},
      // The input on the default humanoid, uncalibrated: the recording replays from the first
      // frame.
      {"EGOREACH_SIMXR_CALIBRATION", "0"}};
  for (const auto& [name, value] : settings)
    qputenv(name, QByteArray::fromStdString(value));
  for (const auto& [name, value] : extra)
    qputenv(name, value);
  Played played;
  auto session = xr::HeadsetSession::create({});
  if (!session) {
    qWarning("%s", session.error().c_str());
    return played;
  }
  played.description = session.value()->description();
  render::QuestionPanel panel;
  auto input =
      xr::HeadsetInput::create(*session.value(), panel, kStatureM, task::Handedness::kRight);
  if (!input) {
    qWarning("%s", input.error().c_str());
    return played;
  }
  const Skeleton& skeleton = input.value()->skeleton();
  const HumanoidMap humanoid = map_humanoid(skeleton).value();
  const std::array<JointIndex, 2> elbows = {humanoid[HumanoidJoint::kLeftLowerArm],
                                            humanoid[HumanoidJoint::kRightLowerArm]};
  Pose pose = make_rest_pose(skeleton);
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  for (int i = 0; i < frames; ++i) {
    auto time_s = session.value()->begin_frame();
    if (!time_s) {
      qWarning("%s", time_s.error().c_str());
      break;
    }
    input.value()->pose_at(time_s.value(), pose);
    const tracking::TrackedDevices& devices = input.value()->devices();
    if (input.value()->tracking_valid(time_s.value())) {
      // The recording's frame whose right grip the runtime reported (exactly: the same
      // derivation), if any.
      int frame = -1;
      float best_m = std::numeric_limits<float>::max();
      for (std::size_t f = 0; f < recorded_.size(); ++f) {
        const float d_m = glm::distance(recorded_[f].grip[tracking::kRight].position_m,
                                        devices.grip[tracking::kRight].position_m) +
                          glm::distance(recorded_[f].grip[tracking::kLeft].position_m,
                                        devices.grip[tracking::kLeft].position_m);
        if (d_m < best_m) {
          best_m = d_m;
          frame = static_cast<int>(f);
        }
      }
      compute_global_transforms(skeleton, pose, global);
      played.frames.push_back(best_m < 1e-4f ? frame : -1);
      played.devices.push_back(devices);
      played.elbows_m.push_back({global[static_cast<std::size_t>(elbows[0])].translation_m,
                                 global[static_cast<std::size_t>(elbows[1])].translation_m});
    }
    if (Status ended = session.value()->end_frame(nullptr); !ended) {
      qWarning("%s", ended.error().c_str());
      break;
    }
  }
  session.value()->exit();
  return played;
}

void TestHeadsetInput::elbow_trackers_bring_the_elbows_closer() {
  EGOREACH_REQUIRE_MOCAP();
  // 300 frames at 180 Hz: 1.7 s of the recording (about 200 of its frames).
  const std::pair<const char*, const char*> fast{"EGOREACH_SIMXR_REFRESH_HZ", "180"};
  const Played without = play({fast}, 300);
  const Played with = play({fast, {"EGOREACH_SIMXR_TRACKERS", "left_elbow,right_elbow"}}, 300);
  QVERIFY2(with.description.find(", Vive trackers") != std::string::npos, with.description.c_str());
  QVERIFY2(without.description.find(", Vive trackers") == std::string::npos,
           without.description.c_str());
  for (const Played* p : {&without, &with}) {
    const auto matched =
        std::count_if(p->frames.begin(), p->frames.end(), [](int f) { return f >= 0; });
    QVERIFY2(matched > 250, qPrintable(QString::number(matched)));
  }
  // The trackers arrive where the recording wears them; the chest and waist, not worn, not.
  for (std::size_t i = 0; i < with.frames.size(); ++i) {
    if (with.frames[i] < 0)
      continue;
    const tracking::TrackedDevices& truth = recorded_[static_cast<std::size_t>(with.frames[i])];
    for (const auto role :
         {tracking::TrackerRole::kLeftElbow, tracking::TrackerRole::kRightElbow}) {
      QVERIFY(with.devices[i].tracker(role).valid);
      QVERIFY(glm::distance(with.devices[i].tracker(role).position_m,
                            truth.tracker(role).position_m) < 1e-4f);
      QVERIFY(std::fabs(glm::dot(with.devices[i].tracker(role).orientation,
                                 truth.tracker(role).orientation)) > 0.99999f);
    }
    QVERIFY(!with.devices[i].tracker(tracking::TrackerRole::kChest).valid);
    QVERIFY(!with.devices[i].tracker(tracking::TrackerRole::kWaist).valid);
    QVERIFY(!without.devices[i < without.devices.size() ? i : 0]
                 .tracker(tracking::TrackerRole::kLeftElbow)
                 .valid);
  }
  // The solver uses them: the elbows come closer to the recorded ones (6.0 cm without, 4.4
  // cm with them, on the development machine: the rest is the skeletons' difference).
  const double without_m = mean_elbow_error_m(without, recorded_elbows_m_);
  const double with_m = mean_elbow_error_m(with, recorded_elbows_m_);
  qInfo(
      "mean elbow error on %s: %.4f m from the head and controllers, %.4f m with elbow "
      "trackers",
      kRecording, without_m, with_m);
  QVERIFY2(with_m < 0.85 * without_m,
           qPrintable(QStringLiteral("%1 vs %2").arg(with_m).arg(without_m)));
}

void TestHeadsetInput::hand_joints_arrive_as_recorded() {
  EGOREACH_REQUIRE_MOCAP();
  const Played played =
      play({{"EGOREACH_SIMXR_REFRESH_HZ", "180"}, {"EGOREACH_SIMXR_HAND_TRACKING", "1"}}, 120);
  QVERIFY2(played.description.find(", hand tracking") != std::string::npos,
           played.description.c_str());
  int compared = 0;
  for (std::size_t i = 0; i < played.frames.size(); ++i) {
    if (played.frames[i] < 0)
      continue;
    const tracking::TrackedDevices& truth = recorded_[static_cast<std::size_t>(played.frames[i])];
    for (int side = 0; side < tracking::kHandCount; ++side) {
      const tracking::HandJoints& got = played.devices[i].hands[static_cast<std::size_t>(side)];
      const tracking::HandJoints& want = truth.hands[static_cast<std::size_t>(side)];
      QVERIFY(got.valid);
      for (int j = 0; j < tracking::kHandJointCount; ++j) {
        const auto joint = static_cast<std::size_t>(j);
        QVERIFY(got.joints[joint].valid);
        QVERIFY2(glm::distance(got.joints[joint].position_m, want.joints[joint].position_m) < 1e-4f,
                 qPrintable(QStringLiteral("hand %1 joint %2").arg(side).arg(j)));
        QVERIFY(std::fabs(glm::dot(got.joints[joint].orientation, want.joints[joint].orientation)) >
                0.99999f);
        QCOMPARE(got.radii_m[joint], want.radii_m[joint]);
        QVERIFY(got.radii_m[joint] > 0.0f);
      }
    }
    ++compared;
  }
  QVERIFY2(compared > 90, qPrintable(QString::number(compared)));
}

QTEST_GUILESS_MAIN(TestHeadsetInput)
#include "test_headset_input.moc"
