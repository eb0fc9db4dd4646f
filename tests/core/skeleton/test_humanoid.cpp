// Humanoid mapping: the two real rigs of the mocap fixtures and synthetic CMU, CMU-BVH,
// Mixamo, VRM and 3ds Max Biped rigs map to the joints a person would pick by hand.
#include <QtTest>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/skeleton/humanoid.h"

using namespace egoreach;

class TestHumanoid : public QObject {
  Q_OBJECT
 private slots:
  void canonical_names_round_trip();
  void maps_real_source_rig();
  void maps_real_makehuman_target_rig();
  void maps_cmu_asf_rig();
  void maps_cmu_bvh_rig();
  void maps_mixamo_rig();
  void maps_vrm_rig();
  void maps_biped_rig_with_spaces();
  void missing_hands_are_reported();
};

namespace {

using H = HumanoidJoint;
using Bones = std::initializer_list<std::pair<const char*, const char*>>;  // name, parent

// A rig from (name, parent name) pairs listed parent-first; "" is the root's parent.
Skeleton make_rig(Bones bones) {
  Skeleton s;
  for (const auto& [name, parent] : bones) {
    const JointIndex p = std::string(parent).empty() ? kNoJoint : s.find(parent);
    if (!std::string(parent).empty() && p == kNoJoint)
      qFatal("bad test rig: %s", parent);
    s.add_joint(name, p, {0.0f, 0.1f, 0.0f});
  }
  return s;
}

// The expected rig joint name of each role; nullptr where the role must stay unmapped.
using Expected = std::initializer_list<std::pair<H, const char*>>;

void verify_map(const Skeleton& rig, Expected expected) {
  Result<HumanoidMap> map = map_humanoid(rig);
  QVERIFY2(map.ok(), map.ok() ? "" : map.error().c_str());
  for (const auto& [role, name] : expected) {
    const JointIndex joint = map.value()[role];
    const std::string got = joint == kNoJoint ? "(none)" : rig.name(joint);
    const std::string want = name == nullptr ? "(none)" : name;
    QVERIFY2(
        got == want,
        qPrintable(QString("%1: got %2, expected %3")
                       .arg(QString::fromUtf8(canonical_name(role).data(),
                                              static_cast<qsizetype>(canonical_name(role).size())))
                       .arg(got.c_str())
                       .arg(want.c_str())));
  }
}

const std::string kMocapDir = EGOREACH_MOCAP_DIR;

Skeleton read_rig(const std::string& file) {
  Result<BvhMotion> motion = read_bvh_file(kMocapDir + "/" + file);
  if (!motion.ok())
    qFatal("%s", motion.error().c_str());
  return motion.value().skeleton;
}

}  // namespace

void TestHumanoid::canonical_names_round_trip() {
  for (int i = 0; i < kHumanoidJointCount; ++i) {
    const auto joint = static_cast<H>(i);
    QCOMPARE(humanoid_joint_from_canonical_name(canonical_name(joint)), std::optional<H>(joint));
  }
  QCOMPARE(canonical_name(H::kLeftUpperArm), std::string_view("LeftUpperArm"));
  QCOMPARE(canonical_name(H::kRightFoot), std::string_view("RightFoot"));
  QVERIFY(!humanoid_joint_from_canonical_name("LeftElbow").has_value());
}

void TestHumanoid::maps_real_source_rig() {
  if (!std::filesystem::exists(kMocapDir + "/source_animation-boca.bvh")) {
    QSKIP("real mocap fixtures not found in EGOREACH_MOCAP_DIR");
  }
  // Chest is Spine3, the joint both shoulders hang from; Neck1 is the upper neck.
  verify_map(read_rig("source_animation-boca.bvh"), {{H::kHips, "Hips"},
                                                     {H::kSpine, "Spine"},
                                                     {H::kChest, "Spine3"},
                                                     {H::kNeck, "Neck"},
                                                     {H::kHead, "Head"},
                                                     {H::kLeftShoulder, "LeftShoulder"},
                                                     {H::kLeftUpperArm, "LeftArm"},
                                                     {H::kLeftLowerArm, "LeftForeArm"},
                                                     {H::kLeftHand, "LeftHand"},
                                                     {H::kRightShoulder, "RightShoulder"},
                                                     {H::kRightUpperArm, "RightArm"},
                                                     {H::kRightLowerArm, "RightForeArm"},
                                                     {H::kRightHand, "RightHand"},
                                                     {H::kLeftUpperLeg, "LeftUpLeg"},
                                                     {H::kLeftLowerLeg, "LeftLeg"},
                                                     {H::kLeftFoot, "LeftFoot"},
                                                     {H::kRightUpperLeg, "RightUpLeg"},
                                                     {H::kRightLowerLeg, "RightLeg"},
                                                     {H::kRightFoot, "RightFoot"}});
}

void TestHumanoid::maps_real_makehuman_target_rig() {
  if (!std::filesystem::exists(kMocapDir + "/target_skeleton.bvh")) {
    QSKIP("real mocap fixtures not found in EGOREACH_MOCAP_DIR");
  }
  // upperarm02 / lowerarm02 / upperleg02 / lowerleg02 are twist joints, shoulder01 a
  // helper between clavicle and upper arm, pelvis.L/.R hang between root and the legs:
  // none of them may be taken. spine01 carries the clavicles.
  verify_map(read_rig("target_skeleton.bvh"), {{H::kHips, "root"},
                                               {H::kSpine, "spine05"},
                                               {H::kChest, "spine01"},
                                               {H::kNeck, "neck01"},
                                               {H::kHead, "head"},
                                               {H::kLeftShoulder, "clavicle.L"},
                                               {H::kLeftUpperArm, "upperarm01.L"},
                                               {H::kLeftLowerArm, "lowerarm01.L"},
                                               {H::kLeftHand, "wrist.L"},
                                               {H::kRightShoulder, "clavicle.R"},
                                               {H::kRightUpperArm, "upperarm01.R"},
                                               {H::kRightLowerArm, "lowerarm01.R"},
                                               {H::kRightHand, "wrist.R"},
                                               {H::kLeftUpperLeg, "upperleg01.L"},
                                               {H::kLeftLowerLeg, "lowerleg01.L"},
                                               {H::kLeftFoot, "foot.L"},
                                               {H::kRightUpperLeg, "upperleg01.R"},
                                               {H::kRightLowerLeg, "lowerleg01.R"},
                                               {H::kRightFoot, "foot.R"}});
}

void TestHumanoid::maps_cmu_asf_rig() {
  // The CMU ASF hierarchy: lwrist sits between lradius and lhand; the hand is lhand.
  // The neck base is lowerneck (upperneck is its upper half).
  const Skeleton rig = make_rig({{"hip", ""},
                                 {"lhipjoint", "hip"},
                                 {"lfemur", "lhipjoint"},
                                 {"ltibia", "lfemur"},
                                 {"lfoot", "ltibia"},
                                 {"ltoes", "lfoot"},
                                 {"rhipjoint", "hip"},
                                 {"rfemur", "rhipjoint"},
                                 {"rtibia", "rfemur"},
                                 {"rfoot", "rtibia"},
                                 {"rtoes", "rfoot"},
                                 {"lowerback", "hip"},
                                 {"upperback", "lowerback"},
                                 {"thorax", "upperback"},
                                 {"lowerneck", "thorax"},
                                 {"upperneck", "lowerneck"},
                                 {"head", "upperneck"},
                                 {"lclavicle", "thorax"},
                                 {"lhumerus", "lclavicle"},
                                 {"lradius", "lhumerus"},
                                 {"lwrist", "lradius"},
                                 {"lhand", "lwrist"},
                                 {"lfingers", "lhand"},
                                 {"lthumb", "lwrist"},
                                 {"rclavicle", "thorax"},
                                 {"rhumerus", "rclavicle"},
                                 {"rradius", "rhumerus"},
                                 {"rwrist", "rradius"},
                                 {"rhand", "rwrist"}});
  verify_map(rig, {{H::kHips, "hip"},
                   {H::kSpine, "lowerback"},
                   {H::kChest, "thorax"},
                   {H::kNeck, "lowerneck"},
                   {H::kHead, "head"},
                   {H::kLeftShoulder, "lclavicle"},
                   {H::kLeftUpperArm, "lhumerus"},
                   {H::kLeftLowerArm, "lradius"},
                   {H::kLeftHand, "lhand"},
                   {H::kRightUpperArm, "rhumerus"},
                   {H::kRightHand, "rhand"},
                   {H::kLeftUpperLeg, "lfemur"},
                   {H::kLeftLowerLeg, "ltibia"},
                   {H::kLeftFoot, "lfoot"},
                   {H::kRightUpperLeg, "rfemur"},
                   {H::kRightFoot, "rfoot"}});
  // Without lowerneck, upperneck is the neck.
  const Skeleton short_neck = make_rig({{"hip", ""},
                                        {"lfemur", "hip"},
                                        {"ltibia", "lfemur"},
                                        {"lfoot", "ltibia"},
                                        {"rfemur", "hip"},
                                        {"rtibia", "rfemur"},
                                        {"rfoot", "rtibia"},
                                        {"thorax", "hip"},
                                        {"upperneck", "thorax"},
                                        {"head", "upperneck"},
                                        {"lhumerus", "thorax"},
                                        {"lradius", "lhumerus"},
                                        {"lhand", "lradius"},
                                        {"rhumerus", "thorax"},
                                        {"rradius", "rhumerus"},
                                        {"rhand", "rradius"}});
  verify_map(short_neck, {{H::kNeck, "upperneck"},
                          {H::kChest, "thorax"},
                          {H::kSpine, nullptr},
                          {H::kLeftShoulder, nullptr}});
}

void TestHumanoid::maps_cmu_bvh_rig() {
  // The CMU BVH conversion ("LeftUpLeg" variant): LowerBack, Spine, Spine1; the
  // shoulders hang from Spine1.
  const Skeleton rig = make_rig({{"Hips", ""},
                                 {"LHipJoint", "Hips"},
                                 {"LeftUpLeg", "LHipJoint"},
                                 {"LeftLeg", "LeftUpLeg"},
                                 {"LeftFoot", "LeftLeg"},
                                 {"LeftToeBase", "LeftFoot"},
                                 {"RHipJoint", "Hips"},
                                 {"RightUpLeg", "RHipJoint"},
                                 {"RightLeg", "RightUpLeg"},
                                 {"RightFoot", "RightLeg"},
                                 {"LowerBack", "Hips"},
                                 {"Spine", "LowerBack"},
                                 {"Spine1", "Spine"},
                                 {"Neck", "Spine1"},
                                 {"Neck1", "Neck"},
                                 {"Head", "Neck1"},
                                 {"LeftShoulder", "Spine1"},
                                 {"LeftArm", "LeftShoulder"},
                                 {"LeftForeArm", "LeftArm"},
                                 {"LeftHand", "LeftForeArm"},
                                 {"LeftFingerBase", "LeftHand"},
                                 {"LThumb", "LeftHand"},
                                 {"RightShoulder", "Spine1"},
                                 {"RightArm", "RightShoulder"},
                                 {"RightForeArm", "RightArm"},
                                 {"RightHand", "RightForeArm"}});
  verify_map(rig, {{H::kHips, "Hips"},
                   {H::kSpine, "LowerBack"},
                   {H::kChest, "Spine1"},
                   {H::kNeck, "Neck"},
                   {H::kLeftUpperArm, "LeftArm"},
                   {H::kRightLowerArm, "RightForeArm"},
                   {H::kLeftUpperLeg, "LeftUpLeg"},
                   {H::kRightLowerLeg, "RightLeg"},
                   {H::kRightFoot, "RightFoot"}});
}

void TestHumanoid::maps_mixamo_rig() {
  // Mixamo: "mixamorig:" namespace, Spine / Spine1 / Spine2 with the shoulders on Spine2,
  // and a forearm twist helper that is not the elbow.
  const Skeleton rig = make_rig({{"mixamorig:Hips", ""},
                                 {"mixamorig:Spine", "mixamorig:Hips"},
                                 {"mixamorig:Spine1", "mixamorig:Spine"},
                                 {"mixamorig:Spine2", "mixamorig:Spine1"},
                                 {"mixamorig:Neck", "mixamorig:Spine2"},
                                 {"mixamorig:Head", "mixamorig:Neck"},
                                 {"mixamorig:HeadTop_End", "mixamorig:Head"},
                                 {"mixamorig:LeftShoulder", "mixamorig:Spine2"},
                                 {"mixamorig:LeftArm", "mixamorig:LeftShoulder"},
                                 {"mixamorig:LeftForeArm", "mixamorig:LeftArm"},
                                 {"mixamorig:LeftForeArmTwist", "mixamorig:LeftForeArm"},
                                 {"mixamorig:LeftHand", "mixamorig:LeftForeArmTwist"},
                                 {"mixamorig:LeftHandIndex1", "mixamorig:LeftHand"},
                                 {"mixamorig:RightShoulder", "mixamorig:Spine2"},
                                 {"mixamorig:RightArm", "mixamorig:RightShoulder"},
                                 {"mixamorig:RightForeArm", "mixamorig:RightArm"},
                                 {"mixamorig:RightHand", "mixamorig:RightForeArm"},
                                 {"mixamorig:LeftUpLeg", "mixamorig:Hips"},
                                 {"mixamorig:LeftLeg", "mixamorig:LeftUpLeg"},
                                 {"mixamorig:LeftFoot", "mixamorig:LeftLeg"},
                                 {"mixamorig:LeftToeBase", "mixamorig:LeftFoot"},
                                 {"mixamorig:RightUpLeg", "mixamorig:Hips"},
                                 {"mixamorig:RightLeg", "mixamorig:RightUpLeg"},
                                 {"mixamorig:RightFoot", "mixamorig:RightLeg"}});
  verify_map(rig, {{H::kHips, "mixamorig:Hips"},
                   {H::kSpine, "mixamorig:Spine"},
                   {H::kChest, "mixamorig:Spine2"},
                   {H::kNeck, "mixamorig:Neck"},
                   {H::kHead, "mixamorig:Head"},
                   {H::kLeftShoulder, "mixamorig:LeftShoulder"},
                   {H::kLeftUpperArm, "mixamorig:LeftArm"},
                   {H::kLeftLowerArm, "mixamorig:LeftForeArm"},
                   {H::kLeftHand, "mixamorig:LeftHand"},
                   {H::kRightHand, "mixamorig:RightHand"},
                   {H::kLeftUpperLeg, "mixamorig:LeftUpLeg"},
                   {H::kLeftLowerLeg, "mixamorig:LeftLeg"},
                   {H::kRightFoot, "mixamorig:RightFoot"}});
}

void TestHumanoid::maps_vrm_rig() {
  // VRM / Unity humanoid bone names; the shoulders hang from upperChest.
  const Skeleton rig = make_rig({{"hips", ""},
                                 {"spine", "hips"},
                                 {"chest", "spine"},
                                 {"upperChest", "chest"},
                                 {"neck", "upperChest"},
                                 {"head", "neck"},
                                 {"leftShoulder", "upperChest"},
                                 {"leftUpperArm", "leftShoulder"},
                                 {"leftLowerArm", "leftUpperArm"},
                                 {"leftHand", "leftLowerArm"},
                                 {"rightShoulder", "upperChest"},
                                 {"rightUpperArm", "rightShoulder"},
                                 {"rightLowerArm", "rightUpperArm"},
                                 {"rightHand", "rightLowerArm"},
                                 {"leftUpperLeg", "hips"},
                                 {"leftLowerLeg", "leftUpperLeg"},
                                 {"leftFoot", "leftLowerLeg"},
                                 {"leftToes", "leftFoot"},
                                 {"rightUpperLeg", "hips"},
                                 {"rightLowerLeg", "rightUpperLeg"},
                                 {"rightFoot", "rightLowerLeg"}});
  verify_map(rig, {{H::kHips, "hips"},
                   {H::kSpine, "spine"},
                   {H::kChest, "upperChest"},
                   {H::kNeck, "neck"},
                   {H::kHead, "head"},
                   {H::kLeftShoulder, "leftShoulder"},
                   {H::kLeftUpperArm, "leftUpperArm"},
                   {H::kLeftLowerArm, "leftLowerArm"},
                   {H::kLeftHand, "leftHand"},
                   {H::kRightShoulder, "rightShoulder"},
                   {H::kRightUpperArm, "rightUpperArm"},
                   {H::kRightLowerArm, "rightLowerArm"},
                   {H::kRightHand, "rightHand"},
                   {H::kLeftUpperLeg, "leftUpperLeg"},
                   {H::kLeftLowerLeg, "leftLowerLeg"},
                   {H::kLeftFoot, "leftFoot"},
                   {H::kRightUpperLeg, "rightUpperLeg"},
                   {H::kRightLowerLeg, "rightLowerLeg"},
                   {H::kRightFoot, "rightFoot"}});
}

void TestHumanoid::maps_biped_rig_with_spaces() {
  // 3ds Max Biped names carry spaces and a rig-wide "Bip01" prefix, and the clavicles
  // hang from the neck: the chest is the joint below the neck, Spine1.
  const Skeleton rig = make_rig({{"Bip01 Pelvis", ""},
                                 {"Bip01 Spine", "Bip01 Pelvis"},
                                 {"Bip01 Spine1", "Bip01 Spine"},
                                 {"Bip01 Neck", "Bip01 Spine1"},
                                 {"Bip01 Head", "Bip01 Neck"},
                                 {"Bip01 L Clavicle", "Bip01 Neck"},
                                 {"Bip01 L UpperArm", "Bip01 L Clavicle"},
                                 {"Bip01 L Forearm", "Bip01 L UpperArm"},
                                 {"Bip01 L Hand", "Bip01 L Forearm"},
                                 {"Bip01 R Clavicle", "Bip01 Neck"},
                                 {"Bip01 R UpperArm", "Bip01 R Clavicle"},
                                 {"Bip01 R Forearm", "Bip01 R UpperArm"},
                                 {"Bip01 R Hand", "Bip01 R Forearm"},
                                 {"Bip01 L Thigh", "Bip01 Pelvis"},
                                 {"Bip01 L Calf", "Bip01 L Thigh"},
                                 {"Bip01 L Foot", "Bip01 L Calf"},
                                 {"Bip01 R Thigh", "Bip01 Pelvis"},
                                 {"Bip01 R Calf", "Bip01 R Thigh"},
                                 {"Bip01 R Foot", "Bip01 R Calf"}});
  verify_map(rig, {{H::kHips, "Bip01 Pelvis"},
                   {H::kSpine, "Bip01 Spine"},
                   {H::kChest, "Bip01 Spine1"},
                   {H::kNeck, "Bip01 Neck"},
                   {H::kHead, "Bip01 Head"},
                   {H::kLeftShoulder, "Bip01 L Clavicle"},
                   {H::kRightLowerArm, "Bip01 R Forearm"},
                   {H::kLeftLowerLeg, "Bip01 L Calf"}});
}

void TestHumanoid::missing_hands_are_reported() {
  const Skeleton rig = make_rig({{"Hips", ""},
                                 {"Spine", "Hips"},
                                 {"Chest", "Spine"},
                                 {"Head", "Chest"},
                                 {"LeftArm", "Chest"},
                                 {"LeftForeArm", "LeftArm"},
                                 {"RightArm", "Chest"},
                                 {"RightForeArm", "RightArm"},
                                 {"LeftUpLeg", "Hips"},
                                 {"LeftLeg", "LeftUpLeg"},
                                 {"LeftFoot", "LeftLeg"},
                                 {"RightUpLeg", "Hips"},
                                 {"RightLeg", "RightUpLeg"},
                                 {"RightFoot", "RightLeg"}});
  Result<HumanoidMap> map = map_humanoid(rig);
  QVERIFY(!map.ok());
  QVERIFY2(map.error().find("LeftHand") != std::string::npos, map.error().c_str());
  QVERIFY2(map.error().find("RightHand") != std::string::npos, map.error().c_str());
  // Only the missing roles are named.
  QVERIFY2(map.error().find("LeftFoot") == std::string::npos, map.error().c_str());
  QVERIFY2(map.error().find("Head") == std::string::npos, map.error().c_str());
  // A hand that is not below its forearm (here hung from the chest) is not that arm's hand.
  const Skeleton misplaced = make_rig({{"Hips", ""},
                                       {"Chest", "Hips"},
                                       {"Head", "Chest"},
                                       {"LeftArm", "Chest"},
                                       {"LeftForeArm", "LeftArm"},
                                       {"LeftHand", "Chest"},
                                       {"RightArm", "Chest"},
                                       {"RightForeArm", "RightArm"},
                                       {"RightHand", "RightForeArm"},
                                       {"LeftUpLeg", "Hips"},
                                       {"LeftLeg", "LeftUpLeg"},
                                       {"LeftFoot", "LeftLeg"},
                                       {"RightUpLeg", "Hips"},
                                       {"RightLeg", "RightUpLeg"},
                                       {"RightFoot", "RightLeg"}});
  Result<HumanoidMap> misplaced_map = map_humanoid(misplaced);
  QVERIFY(!misplaced_map.ok());
  QVERIFY(misplaced_map.error().find("LeftHand") != std::string::npos);
  QVERIFY(misplaced_map.error().find("RightHand") == std::string::npos);
}

QTEST_APPLESS_MAIN(TestHumanoid)
#include "test_humanoid.moc"
