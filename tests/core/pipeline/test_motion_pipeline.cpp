// The per-frame pipeline on the real recording: identity at 0 dB, bone lengths, contacts
// kept under gain, +3 dB about doubling the gap away from the body, no allocation.
#include <QtTest>

#include <algorithm>

#include <glm/geometric.hpp>

#include "../support/allocation_counter.h"
#include "../support/face_touches.h"
#include "../support/mocap_fixtures.h"
#include "egoreach/core/pipeline/motion_pipeline.h"

using namespace egoreach;
using namespace egoreach::test;

class TestMotionPipeline : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void zero_db_reproduces_the_recording();
  void bone_lengths_never_change();
  void contacts_stay_contacts_under_gain();
  void three_db_about_doubles_the_gap_away_from_the_body();
  void steady_state_allocates_nothing();
  void tracking_loss_fades_the_distortion_out();
  void full_extension_shows_the_real_arm();

 private:
  std::optional<BvhMotion> motion_;
  std::optional<BodyModel> body_;
};

namespace {

std::vector<RigidTransform> fk(const Skeleton& skeleton, const Pose& pose) {
  std::vector<RigidTransform> global(skeleton.joint_count());
  compute_global_transforms(skeleton, pose, global);
  return global;
}

}  // namespace

void TestMotionPipeline::initTestCase() {
  if (!mocap_available())
    return;
  motion_ = load_motion("source_animation-boca.bvh");
  body_ = load_calibrated_body(*motion_, "source_surface.csv");
}

void TestMotionPipeline::zero_db_reproduces_the_recording() {
  EGOREACH_REQUIRE_MOCAP();
  PipelineSettings settings;
  settings.distorted = {true, true, true, true};
  MotionPipeline pipeline(motion_->skeleton, *body_, settings);
  Pose tracked = motion_->pose_at(0), avatar = tracked;
  float worst = 0.0f;
  for (int f = 0; f < motion_->frame_count; ++f) {
    motion_->pose_at(f, tracked);
    pipeline.run(tracked, f * motion_->frame_time_s, avatar);
    const auto a = fk(motion_->skeleton, tracked), b = fk(motion_->skeleton, avatar);
    for (std::size_t j = 0; j < a.size(); ++j)
      worst = std::max(worst, glm::distance(a[j].translation_m, b[j].translation_m));
  }
  QVERIFY2(worst < 1e-4f, qPrintable(QString("worst joint error %1 m").arg(worst)));
}

void TestMotionPipeline::bone_lengths_never_change() {
  EGOREACH_REQUIRE_MOCAP();
  for (const double gain_db : {-6.0, 6.0}) {
    PipelineSettings settings;
    settings.distortion = Distortion::linear_gain(gain_db);
    settings.distorted = {true, true, true, true};
    MotionPipeline pipeline(motion_->skeleton, *body_, settings);
    Pose tracked = motion_->pose_at(0), avatar = tracked;
    for (int f = 0; f < motion_->frame_count; f += 7) {
      motion_->pose_at(f, tracked);
      pipeline.run(tracked, f * motion_->frame_time_s, avatar);
      const auto a = fk(motion_->skeleton, tracked), b = fk(motion_->skeleton, avatar);
      for (JointIndex j = 1; j < motion_->skeleton.joint_count(); ++j) {
        const JointIndex p = motion_->skeleton.parent(j);
        const float before = glm::distance(a[j].translation_m, a[p].translation_m);
        const float after = glm::distance(b[j].translation_m, b[p].translation_m);
        QVERIFY2(std::abs(before - after) < 1e-5f,
                 qPrintable(QString("frame %1 joint %2").arg(f).arg(j)));
      }
    }
  }
}

void TestMotionPipeline::contacts_stay_contacts_under_gain() {
  EGOREACH_REQUIRE_MOCAP();
  // True touches are made from the recording's real frames (face_touches.h). At every gain
  // from -9 to +9 dB the displayed hand (its palm centre, after the limb IK) stays on the
  // spot: it moves by less than 0.1 mm.
  const Effector hand = Effector::kRightHand;
  Pose tracked = motion_->pose_at(0);
  int contacts = 0;
  float worst_m = 0.0f;
  for (int f = 0; f < motion_->frame_count; f += 3) {
    motion_->pose_at(f, tracked);
    if (!touch_the_face(motion_->skeleton, *body_, hand, tracked))
      continue;
    ++contacts;
    BodyState state(*body_);
    state.update(*body_, fk(motion_->skeleton, tracked));
    const glm::vec3 real_palm = state.effector_goal_world_m(*body_, hand);
    for (const double gain_db : {-9.0, -6.0, -3.0, 3.0, 6.0, 9.0}) {
      PipelineSettings settings;
      settings.distortion = Distortion::linear_gain(gain_db);
      MotionPipeline pipeline(motion_->skeleton, *body_, settings);
      Pose avatar = tracked;
      pipeline.run(tracked, 0.0, avatar);
      state.update(*body_, fk(motion_->skeleton, avatar));
      const float moved_m = glm::distance(state.effector_goal_world_m(*body_, hand), real_palm);
      worst_m = std::max(worst_m, moved_m);
      QVERIFY2(
          moved_m < 1e-4f,
          qPrintable(QString("frame %1 at %2 dB: moved %3 m").arg(f).arg(gain_db).arg(moved_m)));
    }
  }
  QVERIFY2(contacts >= 20, qPrintable(QString("only %1 contact frames").arg(contacts)));
  qInfo("%d contact frames, worst displacement %.3g m", contacts, static_cast<double>(worst_m));
}

void TestMotionPipeline::three_db_about_doubles_the_gap_away_from_the_body() {
  EGOREACH_REQUIRE_MOCAP();
  // Away from the body (gap > 10 cm) and inside the reach fade (weight 1), +3 dB (x1.995)
  // multiplies every element's gap; the decoded goal is their weighted blend, whose
  // directions disagree, so the nearest gap grows by less than x2 and the ratio is only
  // "about" 2: we accept a median ratio in [1.5, 2.1] and no frame outside [1.0, 2.5].
  PipelineSettings settings;
  settings.distortion = Distortion::linear_gain(3.0);
  settings.distorted = {false, true, false, false};
  MotionPipeline pipeline(motion_->skeleton, *body_, settings);
  Pose tracked = motion_->pose_at(0), avatar = tracked;
  std::vector<float> ratios;
  for (int f = 0; f < motion_->frame_count; f += 2) {
    motion_->pose_at(f, tracked);
    const FrameReport& report = pipeline.run(tracked, f * motion_->frame_time_s, avatar);
    const EffectorReport& r = report.effectors[1];
    if (r.nearest_gap_m < 0.10f || r.reach_weight < 1.0f || !r.reached)
      continue;
    const float after = nearest_gap(*body_, fk(motion_->skeleton, avatar), Effector::kRightHand);
    ratios.push_back(after / r.nearest_gap_m);
  }
  QVERIFY(ratios.size() > 50);
  std::sort(ratios.begin(), ratios.end());
  const float median = ratios[ratios.size() / 2];
  qInfo("%zu frames, gap ratio min %.2f median %.2f max %.2f", ratios.size(),
        double(ratios.front()), double(median), double(ratios.back()));
  QVERIFY(median > 1.5f && median < 2.1f);
  QVERIFY(ratios.front() > 1.0f && ratios.back() < 2.5f);
}

void TestMotionPipeline::steady_state_allocates_nothing() {
  EGOREACH_REQUIRE_MOCAP();
  PipelineSettings settings;
  settings.distortion = Distortion::linear_gain(3.0);
  settings.distorted = {true, true, true, true};
  settings.output_filter = OneEuroParams{};
  settings.max_goal_speed_m_per_s = 3.0f;
  settings.tracking_loss_fade_s = std::pair{0.3, 0.3};
  MotionPipeline pipeline(motion_->skeleton, *body_, settings);
  Pose tracked = motion_->pose_at(0), avatar = tracked;
  pipeline.run(tracked, 0.0, avatar);
  const long before = allocation_count();
  for (int f = 1; f < motion_->frame_count; ++f) {
    motion_->pose_at(f, tracked);
    pipeline.run(tracked, f * motion_->frame_time_s, avatar, f % 100 < 90);
  }
  QCOMPARE(allocation_count() - before, 0L);
}

void TestMotionPipeline::tracking_loss_fades_the_distortion_out() {
  EGOREACH_REQUIRE_MOCAP();
  // Tracking lost at 1 s: after the 0.3 s fade the avatar is the tracked pose again.
  PipelineSettings settings;
  settings.distortion = Distortion::linear_gain(6.0);
  settings.tracking_loss_fade_s = std::pair{0.3, 0.3};
  MotionPipeline pipeline(motion_->skeleton, *body_, settings);
  const Pose tracked = motion_->pose_at(300);  // hand away from the body
  Pose avatar = tracked;
  float shift_while_tracked = 0.0f, shift_after_fade = 1.0f;
  for (int i = 0; i <= 180; ++i) {
    const double t = i / 120.0;
    const FrameReport& r = pipeline.run(tracked, t, avatar, t < 1.0);
    const float shift =
        glm::distance(r.effectors[1].real_goal_world_m, r.effectors[1].avatar_goal_world_m);
    if (i == 100)
      shift_while_tracked = shift;
    if (t >= 1.0 + 0.3 + 1e-6)
      shift_after_fade = std::min(shift_after_fade, shift);
  }
  QVERIFY(shift_while_tracked > 0.05f);
  QVERIFY2(shift_after_fade < 1e-5f, qPrintable(QString::number(shift_after_fade)));
}

void TestMotionPipeline::full_extension_shows_the_real_arm() {
  EGOREACH_REQUIRE_MOCAP();
  // The T-pose of the first frame with both arms made fully straight (the IK is asked for
  // the hand beyond reach): the real hands are on their reachable spheres, where the fade
  // leaves no distortion, even at +9 dB (x7.9).
  Pose tracked = motion_->pose_at(0);
  auto global = fk(motion_->skeleton, tracked);
  for (int e : {0, 1}) {
    const EffectorShape& shape = body_->effectors[e];
    const LimbChain chain{shape.limb_root, shape.limb_mid, shape.joint};
    const glm::vec3 root = global[shape.limb_root].translation_m;
    const glm::vec3 beyond = root + 2.0f * (global[shape.joint].translation_m - root);
    LimbIkSolver solver;
    meet_limb_goal(motion_->skeleton, chain, solver, beyond, global[shape.joint].rotation, tracked,
                   global);
    global = fk(motion_->skeleton, tracked);
  }
  PipelineSettings settings;
  settings.distortion = Distortion::linear_gain(9.0);
  PipelineSettings unlimited = settings;
  unlimited.limit_to_reach = false;
  MotionPipeline pipeline(motion_->skeleton, *body_, settings);
  MotionPipeline free_pipeline(motion_->skeleton, *body_, unlimited);
  Pose avatar = tracked, free_avatar = tracked;
  const FrameReport limited = pipeline.run(tracked, 0.0, avatar);
  const FrameReport& free_report = free_pipeline.run(tracked, 0.0, free_avatar);
  const auto shift = [](const EffectorReport& r) {
    return glm::distance(r.real_goal_world_m, r.avatar_goal_world_m);
  };
  for (int e : {0, 1}) {
    QVERIFY2(limited.effectors[e].reach_weight < 1e-3f,
             qPrintable(QString::number(limited.effectors[e].reach_weight)));
    QVERIFY2(shift(limited.effectors[e]) < 1e-3f,
             qPrintable(QString::number(shift(limited.effectors[e]))));
    QVERIFY(shift(free_report.effectors[e]) > 0.01f);  // without the limit the arm would turn
  }
}

QTEST_APPLESS_MAIN(TestMotionPipeline)
#include "test_motion_pipeline.moc"
