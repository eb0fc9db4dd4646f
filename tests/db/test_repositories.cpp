// The repositories against every backend: SQLite always, PostgreSQL when
// EGOREACH_TEST_PGSQL names a server. Values round-trip exactly, aggregates match sums
// worked out by hand, bad input is refused naming the field, and a session abandoned by
// its process is marked interrupted by the next open with its trials intact.
#include <QtTest>

#include <cmath>
#include <functional>

#include <QSqlError>
#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

Q_DECLARE_METATYPE(egoreach::db::Backend)

class TestRepositories : public QObject {
  Q_OBJECT
 private slots:
  void patients_round_trip_data() { backends(); }
  void patients_round_trip();
  void patients_are_archived_never_deleted_data() { backends(); }
  void patients_are_archived_never_deleted();
  void patient_body_round_trips_and_bad_body_stores_nothing_data() { backends(); }
  void patient_body_round_trips_and_bad_body_stores_nothing();
  void program_distortion_round_trips_and_bad_shape_stores_nothing_data() { backends(); }
  void program_distortion_round_trips_and_bad_shape_stores_nothing();
  void programs_keep_one_active_and_check_limits_data() { backends(); }
  void programs_keep_one_active_and_check_limits();
  void trials_commit_list_and_progress_data() { backends(); }
  void trials_commit_list_and_progress();
  void trial_details_migrate_round_trip_and_refuse_bad_json_data() { backends(); }
  void trial_details_migrate_round_trip_and_refuse_bad_json();
  void calibrations_staircases_questionnaires_assessments_data() { backends(); }
  void calibrations_staircases_questionnaires_assessments();
  void stored_scores_follow_from_the_answers_data() { backends(); }
  void stored_scores_follow_from_the_answers();
  void censored_jnds_migrate_and_round_trip_data() { backends(); }
  void censored_jnds_migrate_and_round_trip();
  void abandoned_session_is_marked_interrupted_data() { backends(); }
  void abandoned_session_is_marked_interrupted();

 private:
  static void backends() {
    QTest::addColumn<Backend>("backend");
    QTest::newRow("sqlite") << Backend::kSqlite;
    QTest::newRow("postgresql") << Backend::kPostgres;
  }
};

#define OPEN_SCRATCH(db_var)                                                                   \
  QFETCH(Backend, backend);                                                                    \
  ScratchDatabase scratch(backend);                                                            \
  EGOREACH_REQUIRE_BACKEND(scratch);                                                           \
  auto db_var##_result = Database::open(scratch.location());                                   \
  QVERIFY2(db_var##_result.ok(), db_var##_result.ok() ? "" : db_var##_result.error().c_str()); \
  const Database& db_var = db_var##_result.value()

namespace {
// Every Fugl-Meyer item scored `value` ("a1=2;a2=2;..."), in the definition's order.
std::string fugl_meyer_items(int value) {
  auto catalogue = instruments::load_default_catalogue();
  if (!catalogue)
    qFatal("%s", catalogue.error().c_str());
  std::string out;
  for (const instruments::Item& item : catalogue.value().find("fugl_meyer_ue")->items)
    out += (out.empty() ? "" : ";") + item.id + "=" + std::to_string(value);
  return out;
}

ProgramData program(std::int64_t patient, double gain) {
  ProgramData p;
  p.patient_id = patient;
  p.name = "plan";
  p.games = {"reach-targets", "fruit-picking"};
  p.sessions_per_week = 4;
  p.trials_per_session = 30;
  p.gain_policy = "below_jnd";
  p.gain_db = gain;
  p.min_gain_db = 0.0;
  p.max_gain_db = 6.0;
  return p;
}

TrialRecord trial(std::int64_t session, int index, double gain, bool success, double speed,
                  double time_s) {
  TrialRecord t;
  t.session_id = session;
  t.trial_index = index;
  t.started_at_ms = 1000 + index * 10000;
  t.ended_at_ms = t.started_at_ms + static_cast<std::int64_t>(time_s * 1000);
  t.target_pos_world_m = {0.125, 1.25, -0.375};
  t.gain_db = gain;
  t.success = success;
  t.movement_time_s = time_s;
  t.peak_speed_m_s = speed;
  t.path_length_ratio = 1.25;
  t.sparc = -1.5;
  t.detected = index % 2 == 0;
  return t;
}
}  // namespace

void TestRepositories::patients_round_trip() {
  OPEN_SCRATCH(db);
  PatientRepository patients(db);
  PatientData d;
  d.pseudonym = "P-042";
  d.full_name = "Jeanne Dupont";
  d.birth_year = 1951;
  d.sex = "female";
  d.handedness = "left";
  d.affected_side = "right";
  d.height_m = 1.625;
  d.notes = "line one\nline two, with \"quotes\"";
  auto id = patients.create(therapist(), d);
  QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
  auto back = patients.get(therapist(), id.value());
  QVERIFY(back.ok());
  const PatientData& b = back.value().data;
  QCOMPARE(b.pseudonym, d.pseudonym);
  QCOMPARE(b.full_name.value(), d.full_name.value());
  QCOMPARE(b.birth_year.value(), 1951);
  QCOMPARE(b.sex, d.sex);
  QCOMPARE(b.handedness, d.handedness);
  QCOMPARE(b.affected_side, d.affected_side);
  QCOMPARE(b.height_m.value(), 1.625);
  QCOMPARE(b.notes, d.notes);
  // Optional fields stay empty.
  auto bare = patients.create(therapist(), patient_named("P-001"));
  QVERIFY(bare.ok());
  QVERIFY(!patients.get(therapist(), bare.value()).value().data.birth_year.has_value());
  QVERIFY(!patients.get(therapist(), bare.value()).value().data.height_m.has_value());
  // The list is ordered by pseudonym.
  auto list = patients.list(therapist());
  QVERIFY(list.ok());
  QCOMPARE(list.value().size(), std::size_t{2});
  QCOMPARE(list.value()[0].pseudonym, std::string("P-001"));
  QCOMPARE(list.value()[1].affected_side, std::string("right"));
  // Bad input names the field; duplicates are refused.
  PatientData bad = d;
  bad.pseudonym = "P-x";
  bad.handedness = "sideways";
  auto r = patients.create(therapist(), bad);
  QVERIFY(!r.ok());
  QVERIFY2(r.error().find("handedness") != std::string::npos, r.error().c_str());
  bad.handedness = "left";
  bad.height_m = 3.5;
  r = patients.create(therapist(), bad);
  QVERIFY(!r.ok() && r.error().find("height_m") != std::string::npos);
  r = patients.create(therapist(), d);
  QVERIFY(!r.ok());
  QVERIFY2(r.error().find("already used") != std::string::npos, r.error().c_str());
  QVERIFY(!patients.get(therapist(), 999).ok());
  QCOMPARE(patients.list(therapist()).value().size(), std::size_t{2});
}

void TestRepositories::patients_are_archived_never_deleted() {
  OPEN_SCRATCH(db);
  PatientRepository patients(db);
  const std::int64_t kept = patients.create(therapist(), patient_named("P-KEPT")).value();
  const std::int64_t p = patients.create(therapist(), patient_named("P-LEAVES")).value();
  ProgramRepository programs(db);
  const std::int64_t prog = programs.create(therapist(), program(p, 2.0)).value();
  SessionRepository sessions(db);
  auto s = sessions.start(therapist(), p, prog, "reach-targets", 1000);
  QVERIFY2(s.ok(), s.ok() ? "" : s.error().c_str());
  QVERIFY(sessions.finish(therapist(), s.value(), SessionStatus::kCompleted, 2000).ok());

  // A kiosk archives nothing, not even its own patient.
  Status refused = patients.set_archived(kiosk(p), p, true);
  QVERIFY(!refused.ok());
  QVERIFY(!patients.get(therapist(), p).value().archived_at_ms.has_value());

  QVERIFY(patients.set_archived(therapist(), p, true).ok());
  const Patient archived = patients.get(therapist(), p).value();
  QVERIFY(archived.archived_at_ms.has_value());
  QCOMPARE(archived.data.pseudonym, std::string("P-LEAVES"));
  // Hidden from the default list, shown by the archived and the complete ones.
  auto active = patients.list(therapist());
  QCOMPARE(active.value().size(), std::size_t{1});
  QCOMPARE(active.value()[0].id, kept);
  auto only_archived = patients.list(therapist(), PatientListScope::kArchived).value();
  QCOMPARE(only_archived.size(), std::size_t{1});
  QCOMPARE(only_archived[0].id, p);
  QVERIFY(only_archived[0].archived);
  QCOMPARE(only_archived[0].session_count, std::int64_t{1});
  QCOMPARE(patients.list(therapist(), PatientListScope::kAll).value().size(), std::size_t{2});
  // Every row kept: the program and the session are still there.
  QCOMPARE(programs.list_for_patient(therapist(), p).value().size(), std::size_t{1});
  QCOMPARE(sessions.list_for_patient(therapist(), p).value().size(), std::size_t{1});
  // No new program, session, or program activation; the errors name the patient.
  auto no_program = programs.create(therapist(), program(p, 1.0));
  QVERIFY(!no_program.ok());
  QVERIFY2(no_program.error().find("'P-LEAVES'") != std::string::npos &&
               no_program.error().find("archived") != std::string::npos,
           no_program.error().c_str());
  QCOMPARE(programs.list_for_patient(therapist(), p).value().size(), std::size_t{1});
  QVERIFY(programs.set_active(therapist(), prog, false).ok());
  Status no_activation = programs.set_active(therapist(), prog, true);
  QVERIFY(!no_activation.ok());
  QVERIFY(no_activation.error().find("'P-LEAVES'") != std::string::npos);
  QVERIFY(!programs.get(therapist(), prog).value().data.active);
  auto no_session = sessions.start(therapist(), p, std::nullopt, "reach-targets", 3000);
  QVERIFY(!no_session.ok());
  QVERIFY2(no_session.error().find("'P-LEAVES'") != std::string::npos, no_session.error().c_str());
  QVERIFY(!sessions.start(kiosk(p), p, std::nullopt, "reach-targets", 3000).ok());
  QCOMPARE(sessions.list_for_patient(therapist(), p).value().size(), std::size_t{1});
  // Archiving twice, or restoring an active patient, is an error that says so.
  Status twice = patients.set_archived(therapist(), p, true);
  QVERIFY(!twice.ok() && twice.error().find("already archived") != std::string::npos);
  Status not_archived = patients.set_archived(therapist(), kept, false);
  QVERIFY(!not_archived.ok() && not_archived.error().find("not archived") != std::string::npos);
  QVERIFY(!patients.set_archived(therapist(), 999, true).ok());

  // Restored: listed again, and prescribed again.
  QVERIFY(patients.set_archived(therapist(), p, false).ok());
  QVERIFY(!patients.get(therapist(), p).value().archived_at_ms.has_value());
  QCOMPARE(patients.list(therapist()).value().size(), std::size_t{2});
  QVERIFY(programs.create(therapist(), program(p, 1.0)).ok());
  QVERIFY(sessions.start(therapist(), p, std::nullopt, "reach-targets", 4000).ok());

  // The audit log records both, by whom, for that patient.
  Principal admin = therapist();
  admin.role = Role::kAdministrator;
  auto audit = AuditLog(db).list(admin, p);
  QVERIFY2(audit.ok(), audit.ok() ? "" : audit.error().c_str());
  int archives = 0, restores = 0;
  for (const AuditEntry& e : audit.value()) {
    if (e.table_name == "patients" && e.action == "archive")
      ++archives;
    if (e.table_name == "patients" && e.action == "restore")
      ++restores;
  }
  QCOMPARE(archives, 1);
  QCOMPARE(restores, 1);
}

void TestRepositories::patient_body_round_trips_and_bad_body_stores_nothing() {
  OPEN_SCRATCH(db);
  PatientRepository patients(db);
  PatientData d = patient_named("P-TAPE");
  d.height_m = 1.58;
  d.body_source = "tape";
  d.shoulder_width_m = 0.365;
  d.upper_arm_m = 0.295;
  d.forearm_m = 0.2375;
  const std::int64_t id = patients.create(therapist(), d).value();
  const PatientData back = patients.get(therapist(), id).value().data;
  QCOMPARE(back.body_source, std::string("tape"));
  QVERIFY(!back.body_calibration_file.has_value());
  const auto body = measured_body(back);
  QVERIFY(body.has_value());
  QCOMPARE(body->stature_m, 1.58);
  QCOMPARE(body->shoulder_width_m, 0.365);
  QCOMPARE(body->upper_arm_m, 0.295);
  QCOMPARE(body->forearm_m, 0.2375);
  // A body from a calibration recording keeps the file's name.
  PatientData cal = d;
  cal.pseudonym = "P-CAL";
  cal.body_source = "calibration";
  cal.body_calibration_file = "calibration pose.bvh";
  const std::int64_t cal_id = patients.create(therapist(), cal).value();
  QCOMPARE(patients.get(therapist(), cal_id).value().data.body_calibration_file.value(),
           std::string("calibration pose.bvh"));
  // Back to the default body: the lengths go.
  PatientData none = d;
  none.body_source = "none";
  none.shoulder_width_m.reset();
  none.upper_arm_m.reset();
  none.forearm_m.reset();
  QVERIFY(patients.update(therapist(), id, none).ok());
  QVERIFY(!measured_body(patients.get(therapist(), id).value().data).has_value());
  QVERIFY(patients.update(therapist(), id, d).ok());

  // Every bad body is refused naming its field, on create and on update, nothing stored.
  struct Bad {
    const char* field;
    std::function<void(PatientData&)> spoil;
  };
  const std::vector<Bad> bad{
      {"shoulder_width_m", [](PatientData& x) { x.shoulder_width_m = 0.9; }},
      {"shoulder_width_m", [](PatientData& x) { x.shoulder_width_m = 0.15; }},
      {"upper_arm_m", [](PatientData& x) { x.upper_arm_m = 0.05; }},
      {"upper_arm_m", [](PatientData& x) { x.upper_arm_m = std::nan(""); }},
      {"forearm_m", [](PatientData& x) { x.forearm_m = 0.6; }},
      {"forearm_m", [](PatientData& x) { x.forearm_m.reset(); }},
      {"height_m", [](PatientData& x) { x.height_m.reset(); }},
      {"body_source", [](PatientData& x) { x.body_source = "guess"; }},
      {"body_source", [](PatientData& x) { x.body_source = "none"; }},  // lengths without a source
      {"body_calibration_file", [](PatientData& x) { x.body_source = "calibration"; }},
      {"body_calibration_file", [](PatientData& x) { x.body_calibration_file = "x.bvh"; }},
  };
  for (const Bad& b : bad) {
    PatientData x = d;
    x.pseudonym = "P-BAD";
    b.spoil(x);
    auto created = patients.create(therapist(), x);
    QVERIFY(!created.ok());
    QVERIFY2(created.error().find(b.field) != std::string::npos, created.error().c_str());
    x.pseudonym = "P-TAPE";
    Status updated = patients.update(therapist(), id, x);
    QVERIFY(!updated.ok());
    QVERIFY2(updated.error().find(b.field) != std::string::npos, updated.error().c_str());
  }
  QCOMPARE(patients.list(therapist(), PatientListScope::kAll).value().size(), std::size_t{2});
  const auto kept = measured_body(patients.get(therapist(), id).value().data);
  QVERIFY(kept.has_value());
  QCOMPARE(kept->shoulder_width_m, 0.365);
  QCOMPARE(kept->forearm_m, 0.2375);
}

void TestRepositories::program_distortion_round_trips_and_bad_shape_stores_nothing() {
  OPEN_SCRATCH(db);
  const std::int64_t p = PatientRepository(db).create(therapist(), patient_named("P")).value();
  ProgramRepository programs(db);
  // Older programs and a plain gain read back as the uniform distortion.
  const std::int64_t uniform = programs.create(therapist(), program(p, 2.0)).value();
  QCOMPARE(programs.get(therapist(), uniform).value().data.distortion, std::string("uniform"));
  ProgramData cosine = program(p, 0.0);
  cosine.gain_policy = "fixed";
  cosine.distortion = "cosine";
  cosine.strength = 0.0625;
  cosine.action_range_m = 0.375;
  const std::int64_t c = programs.create(therapist(), cosine).value();
  const ProgramData back = programs.get(therapist(), c).value().data;
  QCOMPARE(back.distortion, std::string("cosine"));
  QCOMPARE(back.strength, 0.0625);
  QCOMPARE(back.action_range_m, 0.375);
  ProgramData exponential = cosine;
  exponential.distortion = "exponential";
  exponential.strength = -1.5;
  const std::int64_t e = programs.create(therapist(), exponential).value();
  QCOMPARE(programs.get(therapist(), e).value().data.strength, -1.5);

  struct Bad {
    const char* field;
    std::function<void(ProgramData&)> spoil;
  };
  const std::vector<Bad> bad{
      {"distortion", [](ProgramData& x) { x.distortion = "quadratic"; }},
      {"strength", [](ProgramData& x) { x.strength = 1.5; }},  // cosine: at most 1 m
      {"strength",
       [](ProgramData& x) {
         x.distortion = "exponential";
         x.strength = 10.5;
       }},
      {"strength", [](ProgramData& x) { x.strength = std::nan(""); }},
      {"action_range_m", [](ProgramData& x) { x.action_range_m = 0.005; }},
      {"action_range_m", [](ProgramData& x) { x.action_range_m = 2.5; }},
      {"gain_policy", [](ProgramData& x) { x.gain_policy = "progressive"; }},
      {"gain_db",
       [](ProgramData& x) {
         x.gain_db = 1.0;
         x.max_gain_db = 6.0;
       }},
      {"strength and action_range_m", [](ProgramData& x) { x.distortion = "uniform"; }},
  };
  for (const Bad& b : bad) {
    ProgramData x = cosine;
    b.spoil(x);
    auto r = programs.create(therapist(), x);
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find(b.field) != std::string::npos, r.error().c_str());
  }
  QCOMPARE(programs.list_for_patient(therapist(), p).value().size(), std::size_t{3});
  QCOMPARE(programs.active_for_patient(therapist(), p).value()->id, e);
}

void TestRepositories::programs_keep_one_active_and_check_limits() {
  OPEN_SCRATCH(db);
  const std::int64_t p = PatientRepository(db).create(therapist(), patient_named("P")).value();
  ProgramRepository programs(db);
  const std::int64_t first = programs.create(therapist(), program(p, 2.0)).value();
  const std::int64_t second = programs.create(therapist(), program(p, 3.5)).value();
  auto active = programs.active_for_patient(therapist(), p);
  QVERIFY(active.ok() && active.value().has_value());
  QCOMPARE(active.value()->id, second);
  QCOMPARE(active.value()->data.gain_db, 3.5);
  QCOMPARE(active.value()->data.games,
           (std::vector<std::string>{"reach-targets", "fruit-picking"}));
  QCOMPARE(active.value()->data.sessions_per_week, 4);
  QVERIFY(!programs.get(therapist(), first).value().data.active);
  // A gain outside the safety limits is refused, and so is a game name with a comma.
  auto r = programs.create(therapist(), program(p, 7.0));
  QVERIFY(!r.ok());
  QVERIFY2(r.error().find("safety limits") != std::string::npos, r.error().c_str());
  ProgramData comma = program(p, 1.0);
  comma.games = {"a,b"};
  QVERIFY(!programs.create(therapist(), comma).ok());
  QCOMPARE(programs.list_for_patient(therapist(), p).value().size(), std::size_t{2});
  QCOMPARE(programs.active_for_patient(therapist(), p).value()->id, second);
}

void TestRepositories::trials_commit_list_and_progress() {
  OPEN_SCRATCH(db);
  const std::int64_t p = PatientRepository(db).create(therapist(), patient_named("P")).value();
  const std::int64_t prog = ProgramRepository(db).create(therapist(), program(p, 2.0)).value();
  SessionRepository sessions(db);
  TrialRepository trials(db);
  auto s1 = sessions.start(therapist(), p, prog, "reach-targets", 5000);
  QVERIFY2(s1.ok(), s1.ok() ? "" : s1.error().c_str());
  // Session 1: gains 1, 2, 3 dB; successes 1, 0, 1; peak speeds 0.5, 0.7, 0.9 m/s;
  // times 1, 2, 3 s. By hand: success rate 2/3, mean gain 2, mean speed 0.7, mean time 2.
  const double gains[] = {1, 2, 3}, speeds[] = {0.5, 0.7, 0.9}, times[] = {1, 2, 3};
  const bool ok[] = {true, false, true};
  for (int i = 0; i < 3; ++i) {
    auto id =
        trials.commit(therapist(), trial(s1.value().id, i, gains[i], ok[i], speeds[i], times[i]));
    QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
  }
  // The same index twice is refused and stores nothing.
  QVERIFY(!trials.commit(therapist(), trial(s1.value().id, 1, 9, true, 1, 1)).ok());
  // A motion recording is stored with its trial, byte for byte.
  MotionBlob blob{
      2, 1, std::string("EGMO\x01\x00\x02\x00\x01\x00\x00\x00", 12) + std::string(48, '\x7f')};
  auto with_motion = trials.commit(therapist(), trial(s1.value().id, 3, 3, true, 0.7, 2), blob);
  QVERIFY(with_motion.ok());
  QVERIFY(sessions.finish(therapist(), s1.value(), SessionStatus::kCompleted, 99000).ok());
  // A finished session takes no more trials.
  auto late = trials.commit(therapist(), trial(s1.value().id, 4, 1, true, 1, 1));
  QVERIFY(!late.ok());
  QVERIFY2(late.error().find("not active") != std::string::npos, late.error().c_str());

  auto listed = trials.list_for_session(therapist(), s1.value().id);
  QVERIFY(listed.ok());
  QCOMPARE(listed.value().size(), std::size_t{4});
  const TrialRecord& t1 = listed.value()[1].record;
  QCOMPARE(t1.trial_index, 1);
  QCOMPARE(t1.gain_db, 2.0);
  QCOMPARE(t1.success, false);
  QCOMPARE(t1.peak_speed_m_s.value(), 0.7);
  QCOMPARE(t1.target_pos_world_m.z, -0.375);
  QCOMPARE(t1.detected.value(), false);
  QVERIFY(!t1.ldlj.has_value());
  auto m = trials.motion(therapist(), with_motion.value());
  QVERIFY(m.ok() && m.value().has_value());
  QCOMPARE(m.value()->bytes, blob.bytes);
  QCOMPARE(m.value()->joint_count, 2);
  QVERIFY(!trials.motion(therapist(), listed.value()[0].id).value().has_value());

  auto s2 = sessions.start(therapist(), p, std::nullopt, "fruit-picking", 200000);
  QVERIFY(s2.ok());
  auto progress = trials.progress(therapist(), p);
  QVERIFY(progress.ok());
  QCOMPARE(progress.value().size(), std::size_t{2});
  const SessionProgress& first = progress.value()[0];
  // Four trials with the motion one (gain 3, success, speed 0.7, time 2): success 3/4,
  // mean gain (1+2+3+3)/4 = 2.25, mean speed (0.5+0.7+0.9+0.7)/4 = 0.7, time 2.
  QCOMPARE(first.trial_count, std::int64_t{4});
  QVERIFY(std::abs(first.success_rate - 0.75) < 1e-12);
  QVERIFY(std::abs(*first.mean_gain_db - 2.25) < 1e-12);
  QVERIFY(std::abs(*first.mean_peak_speed_m_s - 0.7) < 1e-12);
  QVERIFY(std::abs(*first.mean_movement_time_s - 2.0) < 1e-12);
  QCOMPARE(progress.value()[1].trial_count, std::int64_t{0});
  QVERIFY(!progress.value()[1].mean_gain_db.has_value());
  auto all = sessions.list_for_patient(therapist(), p);
  QCOMPARE(all.value()[0].status, SessionStatus::kCompleted);
  QCOMPARE(all.value()[0].ended_at_ms.value(), std::int64_t{99000});
  QCOMPARE(all.value()[1].status, SessionStatus::kActive);
  // Bad values name the field.
  TrialRecord bad = trial(s2.value().id, 0, 1, true, -1, 1);
  auto r = trials.commit(therapist(), bad);
  QVERIFY(!r.ok() && r.error().find("peak_speed_m_s") != std::string::npos);
  bad = trial(s2.value().id, 0, std::nan(""), true, 1, 1);
  QVERIFY(!trials.commit(therapist(), bad).ok());
  QVERIFY(!trials.commit(therapist(), trial(424242, 0, 1, true, 1, 1)).ok());
  QVERIFY(sessions.finish(therapist(), s2.value(), SessionStatus::kAborted).ok());
}

void TestRepositories::trial_details_migrate_round_trip_and_refuse_bad_json() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  // A database at schema version 3 (before trials.details) with one trial.
  std::int64_t p = 0, old_session = 0;
  {
    OpenOptions v3;
    v3.target_version = 3;
    auto old = Database::open(scratch.location(), v3);
    QVERIFY2(old.ok(), old.ok() ? "" : old.error().c_str());
    QCOMPARE(old.value().schema_version().value(), 3);
    p = insert_old_patient(old.value(), "OLD");
    auto s = SessionRepository(old.value()).start(therapist(), p, std::nullopt, "g", 1000);
    QVERIFY(s.ok());
    old_session = s.value().id;
    QSqlQuery q(old.value().connection());
    QVERIFY(q.prepare(QStringLiteral(
        "INSERT INTO trials (session_id, trial_index, started_at_ms, ended_at_ms, target_x_m, "
        "target_y_m, target_z_m, gain_db, success, movement_time_s) VALUES "
        "(?, 0, 1000, 2500, 0.125, 1.25, -0.375, 2.5, 1, 1.5)")));
    q.addBindValue(static_cast<qlonglong>(old_session));
    QVERIFY2(q.exec(), qPrintable(q.lastError().text()));
    QVERIFY(SessionRepository(old.value())
                .finish(therapist(), s.value(), SessionStatus::kCompleted, 5000)
                .ok());
  }
  auto opened = Database::open(scratch.location());  // migrates to the latest version
  QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
  const Database& db = opened.value();
  QCOMPARE(db.schema_version().value(), latest_schema_version());
  TrialRepository trials(db);
  auto old_trials = trials.list_for_session(therapist(), old_session);
  QVERIFY2(old_trials.ok(), old_trials.ok() ? "" : old_trials.error().c_str());
  QCOMPARE(old_trials.value().size(), std::size_t{1});
  const TrialRecord& old_trial = old_trials.value()[0].record;
  QVERIFY(!old_trial.details_json.has_value());
  QCOMPARE(old_trial.gain_db, 2.5);
  QCOMPARE(old_trial.movement_time_s.value(), 1.5);
  QCOMPARE(old_trial.ended_at_ms, std::int64_t{2500});

  // New trials keep their details text exactly: quotes, escapes, non-ASCII UTF-8, and a
  // trajectory-sized text (a 90 Hz trial of several seconds is tens of kilobytes).
  auto s = SessionRepository(db).start(therapist(), p, std::nullopt, "g", 10000);
  QVERIFY(s.ok());
  const std::string small = R"({"rule": "speed >= 5% of peak \"onset\"", "note": "caf\u00e9 / caf)"
                            "\xc3\xa9"
                            R"(\n", "reaches": [{"real": {"sparc": -1.625}, "displayed": null}]})";
  std::string large = R"({"time_s": [)";
  for (int i = 0; i < 20000; ++i)
    large += (i > 0 ? ", " : "") + std::to_string(i) + ".0111111111";
  large += "]}";
  QVERIFY(large.size() > 200000);
  TrialRecord a = trial(s.value().id, 0, 1, true, 0.5, 1);
  a.details_json = small;
  TrialRecord b = trial(s.value().id, 1, 1, true, 0.5, 1);
  b.details_json = large;
  TrialRecord c = trial(s.value().id, 2, 1, true, 0.5, 1);  // no details: NULL, not ""
  for (const TrialRecord& t : {a, b, c}) {
    auto id = trials.commit(therapist(), t);
    QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
  }
  // Bad JSON is refused naming the field, and stores nothing.
  const std::vector<std::string> bad = {
      "", "not json", "[1, 2]", "42", R"({"a": 1)", R"({"a": 1} {"b": 2})", "{\"a\": \"\xff\"}"};
  for (const std::string& text : bad) {
    TrialRecord t = trial(s.value().id, 3, 1, true, 0.5, 1);
    t.details_json = text;
    auto r = trials.commit(therapist(), t);
    QVERIFY2(!r.ok(), text.c_str());
    QVERIFY2(r.error().find("details_json") != std::string::npos, r.error().c_str());
  }
  auto listed = trials.list_for_session(therapist(), s.value().id);
  QVERIFY(listed.ok());
  QCOMPARE(listed.value().size(), std::size_t{3});
  QCOMPARE(listed.value()[0].record.details_json.value(), small);
  QVERIFY(listed.value()[1].record.details_json.value() == large);  // QCOMPARE would print 200 KB
  QVERIFY(!listed.value()[2].record.details_json.has_value());
  auto by_patient = trials.list_for_patient(therapist(), p);
  QVERIFY(by_patient.ok());
  QCOMPARE(by_patient.value().size(), std::size_t{4});
  QVERIFY(!by_patient.value()[0].record.details_json.has_value());  // the old session first
  QCOMPARE(by_patient.value()[1].record.details_json.value(), small);
  QVERIFY(SessionRepository(db).finish(therapist(), s.value(), SessionStatus::kCompleted).ok());
}

void TestRepositories::calibrations_staircases_questionnaires_assessments() {
  OPEN_SCRATCH(db);
  const std::int64_t p = PatientRepository(db).create(therapist(), patient_named("P")).value();
  CalibrationRepository cal(db);
  QVERIFY(cal.create(therapist(), {p, 0.38, 0.58, 0.6, 1.55, 4.0, "old"}, 100).ok());
  QVERIFY(cal.create(therapist(), {p, 0.39, 0.59, 0.61, 1.56, std::nullopt, "new"}, 200).ok());
  auto latest = cal.latest(therapist(), p);
  QVERIFY(latest.ok() && latest.value().has_value());
  QCOMPARE(latest.value()->data.body_model, std::string("new"));
  QVERIFY(!latest.value()->data.jnd_db.has_value());
  auto bad_cal = cal.create(therapist(), {p, 0.38, 2.0, 0.6, 1.55, 4.0, ""});
  QVERIFY(!bad_cal.ok() && bad_cal.error().find("left_arm_length_m") != std::string::npos);

  StaircaseRunRepository runs(db);
  StaircaseRunData sr;
  sr.patient_id = p;
  sr.method = "updown";
  sr.jnd_db = 4.375;
  sr.se_db = 0.25;
  sr.steps = {{9.0, true}, {8.5, true}, {8.0, false}, {0.1 + 0.2, true}};
  QVERIFY(runs.create(therapist(), sr).ok());
  auto listed = runs.list_for_patient(therapist(), p);
  QVERIFY(listed.ok());
  QCOMPARE(listed.value().size(), std::size_t{1});
  QCOMPARE(listed.value()[0].data.jnd_db, 4.375);
  QCOMPARE(listed.value()[0].data.steps.size(), std::size_t{4});
  QCOMPARE(listed.value()[0].data.steps[2].answered_yes, false);
  QCOMPARE(listed.value()[0].data.steps[3].level_db, 0.1 + 0.2);  // exact, 17 digits
  sr.method = "guess";
  QVERIFY(!runs.create(therapist(), sr).ok());

  QuestionnaireRepository q(db);
  QuestionnaireResponseData resp;
  resp.patient_id = p;
  resp.instrument = "sus";
  resp.instrument_version = "1.0";
  // SUS: odd items 5, even items 1 -> 2.5 * (5 * 4 + 5 * 4) = 100.
  for (int i = 1; i <= 10; ++i)
    resp.answers["q" + std::to_string(i)] = i % 2 == 1 ? 5 : 1;
  resp.scores["total"] = 100;
  QVERIFY(q.create(therapist(), resp).ok());
  auto responses = q.list_for_patient(therapist(), p);
  QVERIFY(responses.ok());
  QCOMPARE(responses.value().size(), std::size_t{1});
  QCOMPARE(responses.value()[0].data.answers, resp.answers);
  QCOMPARE(responses.value()[0].data.scores.at("total"), 100.0);

  AssessmentRepository a(db);
  const std::string all_two = fugl_meyer_items(2);
  QVERIFY(a.create(therapist(), {p, "fugl_meyer_ue", "left", 66, all_two, "1.0"}).ok());
  auto over = a.create(therapist(), {p, "fugl_meyer_ue", "left", 67, all_two, "1.0"});
  QVERIFY2(!over.ok() && over.error().find("score 'total' 67 does not follow from the answers "
                                           "(they score 66)") != std::string::npos,
           over.ok() ? "" : over.error().c_str());
  QVERIFY(!a.create(therapist(), {p, "arat", "left", 58, "", "1.0"}).ok());
  QVERIFY(!a.create(therapist(), {p, "mmse", "left", 5, "", "1.0"}).ok());
  QVERIFY(!a.create(therapist(), {p, "arat", "middle", 5, "", "1.0"}).ok());
  QCOMPARE(a.list_for_patient(therapist(), p).value().size(), std::size_t{1});
  const Assessment stored = a.list_for_patient(therapist(), p).value()[0];
  QCOMPARE(stored.data.instrument_version, std::string("1.0"));
  QCOMPARE(stored.data.items, all_two);
}

void TestRepositories::stored_scores_follow_from_the_answers() {
  OPEN_SCRATCH(db);
  const std::int64_t p = PatientRepository(db).create(therapist(), patient_named("P")).value();
  QuestionnaireRepository q(db);
  // VEQ: ownership, agency, change are means of items 1-4, 5-8, 9-12 (Roth & Latoschik).
  QuestionnaireResponseData veq;
  veq.patient_id = p;
  veq.instrument = "veq";
  veq.instrument_version = "1.0";
  const int x[] = {7, 6, 5, 4, 1, 2, 3, 4, 7, 7, 7, 6};
  const char* ids[] = {"ow1", "ow2", "ow3", "ow4", "ag1", "ag2",
                       "ag3", "ag4", "ch1", "ch2", "ch3", "ch4"};
  for (int k = 0; k < 12; ++k)
    veq.answers[ids[k]] = x[k];
  // Given without scores: the repository stores the scorer's.
  QVERIFY(q.create(therapist(), veq).ok());
  const auto refused = [&](const QuestionnaireResponseData& d, const std::string& expected) {
    auto r = q.create(therapist(), d);
    QVERIFY2(!r.ok() && r.error().find(expected) != std::string::npos,
             r.ok() ? expected.c_str() : r.error().c_str());
  };
  QuestionnaireResponseData bad = veq;
  bad.scores = {{"ownership", 5.5}, {"agency", 2.0}};
  refused(bad, "score 'agency' 2 does not follow from the answers (they score 2.5)");
  bad.scores = {{"total", 4.0}};
  refused(bad, "score 'total' is not one of its scores");
  bad.scores = {{"ownership", std::nan("")}};
  refused(bad, "score 'ownership' nan does not follow");
  bad = veq;
  bad.answers.erase("ag3");
  refused(bad, "item 'ag3': no answer");
  bad = veq;
  bad.answers["ch2"] = 8;
  refused(bad, "item 'ch2': answer 8 is not an integer from 1 to 7");
  bad.answers["ch2"] = 6.5;
  refused(bad, "item 'ch2': answer 6.5");
  bad = veq;
  bad.answers["q13"] = 1;
  refused(bad, "'q13' is not one of its items");
  bad = veq;
  bad.instrument_version = "2.0";
  refused(bad, "version '2.0' is not the built-in definition's (1.0)");
  bad.instrument_version.clear();
  refused(bad, "version '' is not the built-in");
  bad = veq;
  bad.instrument = "ipq";
  refused(bad, "unknown instrument 'ipq'");
  veq.scores = {{"ownership", 5.5}, {"agency", 2.5}};  // right: accepted
  QVERIFY(q.create(therapist(), veq).ok());
  auto responses = q.list_for_patient(therapist(), p);
  QVERIFY(responses.ok());
  QCOMPARE(responses.value().size(), std::size_t{2});
  for (const QuestionnaireResponse& r : responses.value()) {
    QCOMPARE(r.data.scores, (std::map<std::string, double>{
                                {"ownership", 5.5}, {"agency", 2.5}, {"change", 6.75}}));
    QCOMPARE(r.data.answers, veq.answers);
  }

  AssessmentRepository a(db);
  const auto refused_assessment = [&](const AssessmentData& d, const std::string& expected) {
    auto r = a.create(therapist(), d);
    QVERIFY2(!r.ok() && r.error().find(expected) != std::string::npos,
             r.ok() ? expected.c_str() : r.error().c_str());
  };
  // ARAT: 3 on each subtest's first item credits the rest: 57 from four items.
  QVERIFY(
      a.create(therapist(), {p, "arat", "left", 57, "grasp1=3;grip1=3;pinch1=3;gross1=3", "1.0"})
          .ok());
  refused_assessment({p, "arat", "left", 56, "grasp1=3;grip1=3;pinch1=3;gross1=3", "1.0"},
                     "score 'total' 56 does not follow from the answers (they score 57)");
  refused_assessment({p, "arat", "left", 54, "grasp1=3;grip1=3;pinch1=3;gross1=2;gross2=1", "1.0"},
                     "item 'gross3': no answer");
  refused_assessment({p, "arat", "left", 57, "grasp1=3;grasp2=2;grip1=3;pinch1=3;gross1=3", "1.0"},
                     "item 'grasp2': answer 2 contradicts");
  refused_assessment(
      {p, "fugl_meyer_ue", "left", 66, fugl_meyer_items(2) + ";a_reflex_flexors=2", "1.0"},
      "entry 'a_reflex_flexors=2' is not one 'item=integer' of its own");
  refused_assessment({p, "fugl_meyer_ue", "left", 0, "a_reflex_flexors=x", "1.0"},
                     "entry 'a_reflex_flexors=x'");
  refused_assessment({p, "fugl_meyer_ue", "left", 0, "", "1.0"}, "no answer");
  refused_assessment({p, "fugl_meyer_ue", "left", 66, fugl_meyer_items(2), ""},
                     "version '' is not the built-in");
  // Box and Block: one row per hand, its own count only.
  QVERIFY(a.create(therapist(), {p, "box_and_block", "right", 61, "blocks_right=61", "1.0"}).ok());
  refused_assessment({p, "box_and_block", "right", 61, "blocks_left=61", "1.0"},
                     "item 'blocks_left' does not count in the right side's score");
  refused_assessment({p, "box_and_block", "left", 60, "blocks_left=61", "1.0"},
                     "score 'left' 60 does not follow");
  refused_assessment({p, "box_and_block", "left", 151, "blocks_left=151", "1.0"},
                     "item 'blocks_left': answer 151 is not an integer from 0 to 150");
  // A questionnaire is not a clinical scale.
  refused_assessment({p, "sus", "left", 50, "", "1.0"}, "not a clinical scale");
  QCOMPARE(a.list_for_patient(therapist(), p).value().size(), std::size_t{2});
}

void TestRepositories::censored_jnds_migrate_and_round_trip() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  // A database at schema version 4 (before the censoring flag) with a calibration and a
  // staircase run: after the migration both read back as located JNDs, unchanged.
  std::int64_t p = 0;
  {
    OpenOptions v4;
    v4.target_version = 4;
    auto old = Database::open(scratch.location(), v4);
    QVERIFY2(old.ok(), old.ok() ? "" : old.error().c_str());
    p = insert_old_patient(old.value(), "OLD");
    QSqlQuery q(old.value().connection());
    QVERIFY(q.prepare(QStringLiteral(
        "INSERT INTO calibrations (patient_id, created_at_ms, shoulder_width_m, "
        "left_arm_length_m, right_arm_length_m, eye_height_m, jnd_db, body_model) VALUES "
        "(?, 100, 0.4, 0.6, 0.6, 1.5, 3.25, '')")));
    q.addBindValue(static_cast<qlonglong>(p));
    QVERIFY2(q.exec(), qPrintable(q.lastError().text()));
    QVERIFY(q.prepare(QStringLiteral(
        "INSERT INTO staircase_runs (patient_id, method, jnd_db, trial_count, levels, "
        "created_at_ms) VALUES (?, 'updown', 4.5, 1, '9:y', 100)")));
    q.addBindValue(static_cast<qlonglong>(p));
    QVERIFY2(q.exec(), qPrintable(q.lastError().text()));
  }
  auto opened = Database::open(scratch.location());
  QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
  const Database& db = opened.value();
  CalibrationRepository cal(db);
  StaircaseRunRepository runs(db);
  auto old_cal = cal.latest(therapist(), p).value();
  QVERIFY(old_cal.has_value());
  QCOMPARE(*old_cal->data.jnd_db, 3.25);
  QCOMPARE(old_cal->data.jnd_censoring, calibration::Censoring::none);
  QCOMPARE(runs.list_for_patient(therapist(), p).value()[0].data.jnd_censoring,
           calibration::Censoring::none);

  // New rows keep their flag: below and above, on both tables.
  for (const auto censoring : {calibration::Censoring::below, calibration::Censoring::above}) {
    CalibrationData data{p, 0.4, 0.6, 0.6, 1.5, 1.75, "", censoring};
    QVERIFY(cal.create(therapist(), data).ok());
    const auto latest = cal.latest(therapist(), p).value();
    QCOMPARE(latest->data.jnd_censoring, censoring);
    QCOMPARE(*latest->data.jnd_db, 1.75);
    StaircaseRunData run;
    run.patient_id = p;
    run.jnd_db = 1.75;
    run.jnd_censoring = censoring;
    QVERIFY(runs.create(therapist(), run).ok());
    QCOMPARE(runs.list_for_patient(therapist(), p).value().back().data.jnd_censoring, censoring);
  }
  // The audit log says the stored JND is a bound.
  auto audit = AuditLog(db).list(Principal::local_operator(), p);
  QVERIFY(audit.ok());
  bool mentioned = false;
  for (const AuditEntry& e : audit.value())
    mentioned = mentioned || e.details.find("jnd above 1.75") != std::string::npos;
  QVERIFY(mentioned);
  // A flag without a JND is refused, naming the field; so is an unknown flag in SQL.
  CalibrationData flag_only{p, 0.4, 0.6, 0.6, 1.5, std::nullopt, "", calibration::Censoring::below};
  auto refused = cal.create(therapist(), flag_only);
  QVERIFY(!refused.ok() && refused.error().find("jnd_censored") != std::string::npos);
  QSqlQuery q(db.connection());
  QVERIFY(q.prepare(QStringLiteral(
      "INSERT INTO staircase_runs (patient_id, method, jnd_db, trial_count, levels, "
      "created_at_ms, jnd_censored) VALUES (?, 'updown', 1.0, 0, '', 1, 'sideways')")));
  q.addBindValue(static_cast<qlonglong>(p));
  QVERIFY(!q.exec());
  QCOMPARE(runs.list_for_patient(therapist(), p).value().size(), std::size_t{3});
}

void TestRepositories::abandoned_session_is_marked_interrupted() {
  OPEN_SCRATCH(db);
  const std::int64_t p = PatientRepository(db).create(therapist(), patient_named("P")).value();
  SessionRepository sessions(db);
  auto running = sessions.start(therapist(), p, std::nullopt, "reach-targets", 1000);
  QVERIFY(running.ok());
  QVERIFY(
      TrialRepository(db).commit(therapist(), trial(running.value().id, 0, 1, true, 1, 2)).ok());
  {
    // Another open while the session's owner lives: not interrupted.
    auto other = Database::open(scratch.location());
    QVERIFY(other.ok());
    QVERIFY(other.value().recovered_sessions().empty());
  }
  running.value().lease.release();  // as when its process dies
  auto next = Database::open(scratch.location());
  QVERIFY(next.ok());
  QCOMPARE(next.value().recovered_sessions(), std::vector<std::int64_t>{running.value().id});
  auto s = SessionRepository(next.value()).get(therapist(), running.value().id);
  QVERIFY(s.ok());
  QCOMPARE(s.value().status, SessionStatus::kInterrupted);
  // It ended with its last committed trial: started 1000 + 0, lasted 2 s.
  QCOMPARE(s.value().ended_at_ms.value(), std::int64_t{3000});
  QCOMPARE(TrialRepository(next.value())
               .list_for_session(therapist(), running.value().id)
               .value()
               .size(),
           std::size_t{1});
  // Only once.
  auto again = Database::open(scratch.location());
  QVERIFY(again.ok() && again.value().recovered_sessions().empty());
}

QTEST_GUILESS_MAIN(TestRepositories)
#include "test_repositories.moc"
