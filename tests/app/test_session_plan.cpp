// What the database makes of a played session (app/session/session_plan): the patient's
// measured body, end to end through a headless session into the stored motion (its
// skeleton has the patient's arm lengths and shoulder width), the default humanoid of the
// height otherwise; the program's distortion function; no session for an archived patient.
#include <QtTest>

#include <cmath>

#include <glm/geometric.hpp>

#include "db_test_support.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/trials.h"
#include "session/headless_session.h"
#include "session/session_plan.h"

using namespace egoreach;
using namespace egoreach::db::testing;

namespace {

glm::vec3 rest_position(const Skeleton& s, const std::string& joint) {
  glm::vec3 p(0.0f);
  for (JointIndex j = s.find(joint); j != kNoJoint; j = s.parent(j))
    p += s.rest_offset_m(j);
  return p;
}

// The skeleton stored with the first trial of a session.
Skeleton played_skeleton(const db::Database& db, std::int64_t session_id) {
  auto trials = db::TrialRepository(db).list_for_session(therapist(), session_id);
  if (!trials || trials.value().empty())
    qFatal("no trials in session %lld", static_cast<long long>(session_id));
  auto blob = db::TrialRepository(db).motion(therapist(), trials.value()[0].id);
  if (!blob || !blob.value())
    qFatal("no motion for the first trial");
  auto recording = db::decode_motion_recording(blob.value()->bytes);
  if (!recording)
    qFatal("%s", recording.error().c_str());
  return recording.value().skeleton;
}

}  // namespace

class TestSessionPlan : public QObject {
  Q_OBJECT
 private slots:
  void the_played_body_has_the_patient_s_measured_dimensions() {
    ScratchDatabase scratch(db::Backend::kSqlite);
    auto opened = db::Database::open(scratch.location());
    QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
    const db::Database& db = opened.value();
    db::PatientData d = patient_named("P-MEASURED");
    d.height_m = 1.58;
    d.body_source = "tape";
    // Far from the proportions of 1.58 m (0.41, 0.29 and 0.23 m).
    d.shoulder_width_m = 0.34;
    d.upper_arm_m = 0.33;
    d.forearm_m = 0.21;
    const std::int64_t p = db::PatientRepository(db).create(therapist(), d).value();
    auto plan = session::plan_session(db, therapist(), p, 2, 7);
    QVERIFY2(plan.ok(), plan.ok() ? "" : plan.error().c_str());
    QVERIFY(plan.value().measured_body);
    QCOMPARE(plan.value().body.upper_arm_m, 0.33);

    session::HeadlessOptions options;
    options.patient_id = p;
    options.game = "reaching";
    options.trials = 2;
    options.progress = nullptr;
    auto played = session::run_headless_session(db, therapist(), options);
    QVERIFY2(played.ok(), played.ok() ? "" : played.error().c_str());
    const Skeleton s = played_skeleton(db, played.value().session_id);
    // Stored to within the recording's precision (0.2 mm).
    for (const char* side : {"Left", "Right"}) {
      const std::string prefix(side);
      QVERIFY(std::abs(glm::length(s.rest_offset_m(s.find(prefix + "LowerArm"))) - 0.33f) < 2e-4f);
      QVERIFY(std::abs(glm::length(s.rest_offset_m(s.find(prefix + "Hand"))) - 0.21f) < 2e-4f);
    }
    const float width =
        glm::length(rest_position(s, "LeftUpperArm") - rest_position(s, "RightUpperArm"));
    QVERIFY2(std::abs(width - 0.34f) < 4e-4f, qPrintable(QString::number(width)));
  }

  void without_dimensions_the_body_is_the_default_of_the_height() {
    ScratchDatabase scratch(db::Backend::kSqlite);
    auto opened = db::Database::open(scratch.location());
    QVERIFY(opened.ok());
    const db::Database& db = opened.value();
    db::PatientData d = patient_named("P-HEIGHT");
    d.height_m = 1.9;
    const std::int64_t p = db::PatientRepository(db).create(therapist(), d).value();
    auto plan = session::plan_session(db, therapist(), p, 2, 7);
    QVERIFY(plan.ok());
    QVERIFY(!plan.value().measured_body);
    QVERIFY(std::abs(plan.value().body.upper_arm_m - 0.186 * 1.9) < 1e-6);  // a float height
    session::HeadlessOptions options;
    options.patient_id = p;
    options.game = "reaching";
    options.trials = 1;
    options.progress = nullptr;
    auto played = session::run_headless_session(db, therapist(), options);
    QVERIFY2(played.ok(), played.ok() ? "" : played.error().c_str());
    const Skeleton s = played_skeleton(db, played.value().session_id);
    QVERIFY(std::abs(glm::length(s.rest_offset_m(s.find("LeftLowerArm"))) - 0.186f * 1.9f) < 2e-4f);
  }

  void the_program_s_distortion_is_played_and_an_archived_patient_gets_no_session() {
    ScratchDatabase scratch(db::Backend::kSqlite);
    auto opened = db::Database::open(scratch.location());
    QVERIFY(opened.ok());
    const db::Database& db = opened.value();
    const std::int64_t p =
        db::PatientRepository(db).create(therapist(), patient_named("P-COS")).value();
    db::ProgramData program;
    program.patient_id = p;
    program.name = "cosine";
    program.games = {"reaching"};
    program.gain_policy = "fixed";
    program.min_gain_db = -3.0;
    program.max_gain_db = 3.0;
    program.distortion = "cosine";
    program.strength = 0.05;
    program.action_range_m = 0.3;
    QVERIFY(db::ProgramRepository(db).create(therapist(), program).ok());
    auto plan = session::plan_session(db, therapist(), p, std::nullopt, 1);
    QVERIFY2(plan.ok(), plan.ok() ? "" : plan.error().c_str());
    QVERIFY(plan.value().prescription.shape.has_value());
    const Distortion& shape = *plan.value().prescription.shape;
    QCOMPARE(shape.kind, DistortionKind::kCosine);
    QCOMPARE(shape.strength, 0.05);
    QCOMPARE(shape.action_range_m, 0.3);
    // f(a_r / 2) = s + a_r / 2 (the formula's peak displacement).
    QVERIFY(std::abs(shape.distorted_distance_m(0.15f) - 0.2f) < 1e-6f);

    QVERIFY(db::PatientRepository(db).set_archived(therapist(), p, true).ok());
    auto refused = session::plan_session(db, therapist(), p, std::nullopt, 1);
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().find("'P-COS'") != std::string::npos, refused.error().c_str());
    session::HeadlessOptions options;
    options.patient_id = p;
    options.game = "reaching";
    options.trials = 1;
    options.progress = nullptr;
    QVERIFY(!session::run_headless_session(db, therapist(), options).ok());
  }
};

QTEST_MAIN(TestSessionPlan)
#include "test_session_plan.moc"
