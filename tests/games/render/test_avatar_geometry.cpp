// The avatar's shapes follow the body model in the displayed pose: one flat triangle per
// mesh triangle at the surface points, a capsule on every limb capsule (same ends, same
// radius), each foot on its capsule, and each hand (palm, four fingers, thumb) along the
// hand's own capsule, within its length, its palm facing the midline when the arm hangs and
// the floor when it is held out level, and turning with the hand joint.
#include <QtTest>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "render/avatar_geometry.h"
#include "render/palette.h"

using namespace egoreach;
using namespace egoreach::render;

namespace {

struct Posed {
  Skeleton skeleton;
  Pose pose;
  BodyModel body;
  std::vector<RigidTransform> global;
  BodyState state;
};

Posed seated_humanoid() {
  Posed p;
  p.skeleton = simulation::make_default_humanoid(1.7f);
  p.pose = simulation::make_seated_pose(p.skeleton);
  p.body = std::move(build_body_from_proportions(p.skeleton, p.pose)).value();
  p.global.resize(static_cast<std::size_t>(p.skeleton.joint_count()));
  compute_global_transforms(p.skeleton, p.pose, p.global);
  p.state = BodyState(p.body);
  p.state.update(p.body, p.global);
  return p;
}

glm::vec3 origin_of(const glm::mat4& m) {
  return glm::vec3(m * glm::vec4(0, 0, 0, 1));
}

float segment_distance(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float t = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

}  // namespace

class TestAvatarGeometry : public QObject {
  Q_OBJECT
 private slots:
  void shapes_follow_the_body_model();
  void hands_lie_along_their_capsules();
  void palms_face_the_midline_or_the_floor();
  void hands_turn_with_their_joint();
};

void TestAvatarGeometry::shapes_follow_the_body_model() {
  const Posed p = seated_humanoid();
  const AvatarGeometry avatar(p.skeleton, p.body);
  DrawList list;
  avatar.append(p.body, p.state, p.global, list);
  QCOMPARE(list.triangles.size(), 3 * p.body.triangles.size());
  for (std::size_t t = 0; t < p.body.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 expected =
          p.state.point_pos_world_m[static_cast<std::size_t>(p.body.triangles[t].points[k])];
      QCOMPARE(list.triangles[3 * t + static_cast<std::size_t>(k)].position_world_m, expected);
    }
    // The normal is the face's, outwards by the mesh's winding.
    const glm::vec3 a = list.triangles[3 * t].position_world_m;
    const glm::vec3 n = glm::normalize(glm::cross(list.triangles[3 * t + 1].position_world_m - a,
                                                  list.triangles[3 * t + 2].position_world_m - a));
    QVERIFY(glm::length(list.triangles[3 * t].normal_world - n) < 1e-5f);
  }
  // Every limb capsule has a cylinder from its start to its end with its radius.
  for (std::size_t c = 0; c < p.body.capsules.size(); ++c) {
    const glm::vec3 a = p.state.capsule_start_world_m[c], b = p.state.capsule_end_world_m[c];
    bool found = false;
    for (const SolidItem& s : list.solids) {
      if (s.shape != Shape::kCylinder)
        continue;
      const glm::vec3 from = origin_of(s.model_world);
      const glm::vec3 to = glm::vec3(s.model_world * glm::vec4(0, 1, 0, 1));
      const glm::vec3 rim = glm::vec3(s.model_world * glm::vec4(1, 0, 0, 1));
      if (glm::length(from - a) < 1e-5f && glm::length(to - b) < 1e-5f) {
        found = true;
        QVERIFY(std::abs(glm::length(rim - from) - p.body.capsules[c].radius_m) < 1e-5f);
      }
    }
    QVERIFY2(found, p.body.capsules[c].name.c_str());
  }
  for (const SolidItem& s : list.solids) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        QVERIFY(std::isfinite(s.model_world[i][j]));
    QCOMPARE(s.emission, 0.0f);  // the body is lit
  }
}

void TestAvatarGeometry::hands_lie_along_their_capsules() {
  const Posed p = seated_humanoid();
  const AvatarGeometry avatar(p.skeleton, p.body);
  for (const Effector hand : {Effector::kLeftHand, Effector::kRightHand}) {
    DrawList only;
    // Nothing but one hand: the body without shapes, by filtering the skin-coloured shapes
    // near that hand.
    avatar.append(p.body, p.state, p.global, only);
    const int i = static_cast<int>(hand);
    const glm::vec3 wrist = p.state.effector_base_world_m[i];
    const glm::vec3 tip = wrist + p.state.effector_axis_world_m[i];
    const float length = glm::length(tip - wrist);
    int skin = 0;
    for (const SolidItem& s : only.solids) {
      if (s.colour != palette::kSkin ||
          glm::length(origin_of(s.model_world) - wrist) > 1.5f * length)
        continue;
      ++skin;
      const glm::vec3 o = origin_of(s.model_world);
      // Every part of the hand (the thumb's tip the farthest) is within 0.4 hand lengths of
      // the hand's axis, and no part reaches past the fingertips.
      QVERIFY(segment_distance(o, wrist, tip) < 0.4f * length);
      QVERIFY(glm::dot(o - wrist, tip - wrist) <= length * length + 1e-5f);
    }
    QCOMPARE(skin, 1 + 5 * 3);  // a palm; five digits of a cylinder and two spheres
  }
}

void TestAvatarGeometry::palms_face_the_midline_or_the_floor() {
  // Hanging arms (the default humanoid's rest pose): palms face the midline (+X is the
  // patient's left, so the left palm faces -X and the right one +X).
  Posed hanging = seated_humanoid();
  const AvatarGeometry a(hanging.skeleton, hanging.body);
  std::vector<RigidTransform> rest(static_cast<std::size_t>(hanging.skeleton.joint_count()));
  compute_global_transforms(hanging.skeleton, make_rest_pose(hanging.skeleton), rest);
  const auto world_normal = [&](const AvatarGeometry& g, const std::vector<RigidTransform>& at,
                                const Posed& p, Effector e) {
    return at[static_cast<std::size_t>(p.body.effector(e).joint)].rotation *
           g.hand_frame(e).palm_normal_joint;
  };
  QVERIFY(glm::dot(world_normal(a, rest, hanging, Effector::kLeftHand), glm::vec3(-1, 0, 0)) >
          0.99f);
  QVERIFY(glm::dot(world_normal(a, rest, hanging, Effector::kRightHand), glm::vec3(1, 0, 0)) >
          0.99f);
  // The thumbs point forward (+Z) with the arms hanging.
  for (const Effector e : {Effector::kLeftHand, Effector::kRightHand}) {
    const glm::vec3 thumb =
        rest[static_cast<std::size_t>(hanging.body.effector(e).joint)].rotation *
        a.hand_frame(e).thumb_side_joint;
    QVERIFY(glm::dot(thumb, glm::vec3(0, 0, 1)) > 0.99f);
  }
  // Arms held out level in the rest pose (a T-pose rig): palms face the floor.
  Posed out = seated_humanoid();
  for (const char* side : {"Left", "Right"}) {
    const float s = std::string(side) == "Left" ? 1.0f : -1.0f;
    const float upper = 0.186f * 1.7f, fore = 0.146f * 1.7f;
    out.skeleton.set_rest_offset_m(out.skeleton.find(std::string(side) + "LowerArm"),
                                   {s * upper, 0, 0});
    out.skeleton.set_rest_offset_m(out.skeleton.find(std::string(side) + "Hand"), {s * fore, 0, 0});
    out.skeleton.set_end_site(out.skeleton.find(std::string(side) + "Hand"), {s * 0.18f, 0, 0});
  }
  out.pose = simulation::make_seated_pose(out.skeleton);
  out.body = std::move(build_body_from_proportions(out.skeleton, out.pose)).value();
  const AvatarGeometry b(out.skeleton, out.body);
  std::vector<RigidTransform> t_rest(static_cast<std::size_t>(out.skeleton.joint_count()));
  compute_global_transforms(out.skeleton, make_rest_pose(out.skeleton), t_rest);
  for (const Effector e : {Effector::kLeftHand, Effector::kRightHand})
    QVERIFY(glm::dot(world_normal(b, t_rest, out, e), glm::vec3(0, -1, 0)) > 0.99f);
}

void TestAvatarGeometry::hands_turn_with_their_joint() {
  Posed p = seated_humanoid();
  const AvatarGeometry avatar(p.skeleton, p.body);
  const auto palm_normal = [&](const Posed& posed) {
    DrawList list;
    avatar.append(posed.body, posed.state, posed.global, list);
    const glm::vec3 wrist =
        posed.state.effector_base_world_m[static_cast<int>(Effector::kRightHand)];
    for (const SolidItem& s : list.solids) {
      if (s.shape == Shape::kBox && s.colour == palette::kSkin &&
          glm::length(origin_of(s.model_world) - wrist) < 0.15f)
        return glm::normalize(glm::vec3(s.model_world[2]));
    }
    return glm::vec3(0.0f);
  };
  const glm::vec3 before = palm_normal(p);
  QVERIFY(glm::dot(before, glm::vec3(1, 0, 0)) > 0.99f);
  // Turn the right hand 90 degrees about its own axis (down, -Y): the palm turns with it.
  const JointIndex hand = p.skeleton.find("RightHand");
  const glm::quat turn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, -1, 0));
  p.pose.local_rotations[hand] = turn * p.pose.local_rotations[hand];
  compute_global_transforms(p.skeleton, p.pose, p.global);
  p.state.update(p.body, p.global);
  const glm::vec3 after = palm_normal(p);
  QVERIFY(glm::length(after - turn * before) < 1e-3f);
}

QTEST_APPLESS_MAIN(TestAvatarGeometry)
#include "test_avatar_geometry.moc"
