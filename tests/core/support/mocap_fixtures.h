#pragma once
// The real motion-capture fixtures of ../shared/mocap, for tests. Each loader QSKIPs
// with a message when the folder is absent (EGOREACH_MOCAP_DIR).

#include <QtTest>

#include <string>
#include <vector>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/skeleton/pose.h"

namespace egoreach::test {

inline std::string mocap_path(const char* file) {
  return std::string(EGOREACH_MOCAP_DIR) + "/" + file;
}

inline bool mocap_available() {
  return QFile::exists(QString::fromStdString(mocap_path("source_animation-boca.bvh")));
}

#define EGOREACH_REQUIRE_MOCAP()                                                          \
  do {                                                                                    \
    if (!egoreach::test::mocap_available())                                               \
      QSKIP("real motion capture not found in " EGOREACH_MOCAP_DIR " (../shared/mocap)"); \
  } while (false)

inline BvhMotion load_motion(const char* file) {
  auto motion = read_bvh_file(mocap_path(file));
  if (!motion)
    qFatal("%s", motion.error().c_str());
  return std::move(motion).value();
}

inline BodyModel load_calibrated_body(const BvhMotion& motion, const char* calibration_file) {
  auto calibration = read_body_calibration_file(mocap_path(calibration_file));
  if (!calibration)
    qFatal("%s", calibration.error().c_str());
  auto body = build_body_from_calibration(motion.skeleton, motion.pose_at(0), calibration.value());
  if (!body)
    qFatal("%s", body.error().c_str());
  return std::move(body).value();
}

// World transforms of every joint at one frame of a recording.
inline std::vector<RigidTransform> global_transforms_at(const BvhMotion& motion, int frame) {
  std::vector<RigidTransform> global(motion.skeleton.joint_count());
  compute_global_transforms(motion.skeleton, motion.pose_at(frame), global);
  return global;
}

}  // namespace egoreach::test
