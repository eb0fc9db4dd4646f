// Roles are enforced in the data layer: a patient kiosk reaches only its own patient,
// never another patient nor any prescription change; staff reach everything.
#include <QtTest>

#include "db_test_support.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/instrument_definitions.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestRoles : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void kiosk_cannot_read_or_change_another_patient();
  void kiosk_cannot_change_any_prescription();
  void kiosk_reads_only_its_own_prescription();
  void kiosk_starts_only_prescribed_games_of_its_patient();
  void kiosk_cannot_record_into_another_patients_session();
  void kiosk_answers_its_own_questionnaires_only();
  void kiosk_cannot_reach_clinical_records_or_audit();
  void staff_reach_every_patient();

 private:
  std::unique_ptr<ScratchDatabase> scratch_;
  std::optional<Database> db_;
  std::int64_t mine_ = 0, other_ = 0, my_program_ = 0, other_program_ = 0;
};

namespace {
// ARAT: 3 on grasp1 credits the grasp subtest (18); grip 2, 0 (then credited 0): 2;
// pinch and gross movement 0: a total of 20.
const char* const kArat20 = "grasp1=3;grip1=2;grip2=0;pinch1=0;pinch2=0;gross1=0;gross2=0";

#define REQUIRE_DENIED(expr)                                                                 \
  do {                                                                                       \
    const auto r_ = (expr);                                                                  \
    QVERIFY2(!r_.ok(), #expr " was allowed");                                                \
    QVERIFY2(r_.error().find("permission denied") != std::string::npos, r_.error().c_str()); \
  } while (false)

ProgramData program_for(std::int64_t patient) {
  ProgramData p;
  p.patient_id = patient;
  p.name = "reaching";
  p.games = {"reach-targets"};
  p.gain_db = 2.0;
  p.min_gain_db = 0.0;
  p.max_gain_db = 4.0;
  return p;
}
}  // namespace

void TestRoles::init() {
  scratch_ = std::make_unique<ScratchDatabase>(Backend::kSqlite);
  auto db = Database::open(scratch_->location());
  QVERIFY(db.ok());
  db_.emplace(std::move(db.value()));
  PatientRepository patients(*db_);
  mine_ = patients.create(therapist(), patient_named("MINE")).value();
  other_ = patients.create(therapist(), patient_named("OTHER")).value();
  ProgramRepository programs(*db_);
  my_program_ = programs.create(therapist(), program_for(mine_)).value();
  other_program_ = programs.create(therapist(), program_for(other_)).value();
}

void TestRoles::cleanup() {
  db_.reset();
  scratch_.reset();
}

void TestRoles::kiosk_cannot_read_or_change_another_patient() {
  const Principal k = kiosk(mine_);
  PatientRepository patients(*db_);
  REQUIRE_DENIED(patients.get(k, other_));
  REQUIRE_DENIED(patients.list(k));
  PatientData changed;
  changed.pseudonym = "HACKED";
  QVERIFY(!patients.update(k, other_, changed).ok());
  QVERIFY(!patients.update(k, mine_, changed).ok());  // not even its own record
  QCOMPARE(patients.get(therapist(), other_).value().data.pseudonym, std::string("OTHER"));
  QCOMPARE(patients.get(therapist(), mine_).value().data.pseudonym, std::string("MINE"));
  REQUIRE_DENIED(patients.create(k, patient_named("NEW")));
  QVERIFY(patients.get(k, mine_).ok());
  REQUIRE_DENIED(SessionRepository(*db_).list_for_patient(k, other_));
  REQUIRE_DENIED(TrialRepository(*db_).progress(k, other_));
  REQUIRE_DENIED(CalibrationRepository(*db_).list_for_patient(k, other_));
}

void TestRoles::kiosk_cannot_change_any_prescription() {
  const Principal k = kiosk(mine_);
  ProgramRepository programs(*db_);
  REQUIRE_DENIED(programs.create(k, program_for(mine_)));
  REQUIRE_DENIED(programs.create(k, program_for(other_)));
  QVERIFY(!programs.set_active(k, my_program_, false).ok());
  QVERIFY(!programs.set_active(k, other_program_, false).ok());
  QVERIFY(programs.get(therapist(), my_program_).value().data.active);
  QVERIFY(programs.get(therapist(), other_program_).value().data.active);
  QCOMPARE(programs.list_for_patient(therapist(), mine_).value().size(), std::size_t{1});
  REQUIRE_DENIED(CalibrationRepository(*db_).create(k, {mine_, 0.4, 0.6, 0.6, 1.6, 3.0, ""}));
}

void TestRoles::kiosk_reads_only_its_own_prescription() {
  const Principal k = kiosk(mine_);
  ProgramRepository programs(*db_);
  REQUIRE_DENIED(programs.get(k, other_program_));
  REQUIRE_DENIED(programs.active_for_patient(k, other_));
  REQUIRE_DENIED(programs.list_for_patient(k, mine_));  // the history is for staff
  auto own = programs.active_for_patient(k, mine_);
  QVERIFY(own.ok());
  QVERIFY(own.value().has_value());
  QCOMPARE(own.value()->id, my_program_);
}

void TestRoles::kiosk_starts_only_prescribed_games_of_its_patient() {
  const Principal k = kiosk(mine_);
  SessionRepository sessions(*db_);
  REQUIRE_DENIED(sessions.start(k, other_, other_program_, "reach-targets"));
  REQUIRE_DENIED(sessions.start(k, mine_, my_program_, "not-prescribed"));
  REQUIRE_DENIED(sessions.start(k, mine_, std::nullopt, "reach-targets"));
  // Another patient's program with its own patient id: refused as not prescribed to it.
  QVERIFY(!sessions.start(k, mine_, other_program_, "reach-targets").ok());
  auto ok = sessions.start(k, mine_, my_program_, "reach-targets");
  QVERIFY2(ok.ok(), ok.ok() ? "" : ok.error().c_str());
  QVERIFY(sessions.finish(k, ok.value(), SessionStatus::kCompleted).ok());
}

void TestRoles::kiosk_cannot_record_into_another_patients_session() {
  SessionRepository sessions(*db_);
  auto theirs = sessions.start(therapist(), other_, other_program_, "reach-targets");
  QVERIFY(theirs.ok());
  TrialRecord t;
  t.session_id = theirs.value().id;
  t.started_at_ms = 1;
  t.ended_at_ms = 2;
  REQUIRE_DENIED(TrialRepository(*db_).commit(kiosk(mine_), t));
  REQUIRE_DENIED(TrialRepository(*db_).list_for_session(kiosk(mine_), theirs.value().id));
  REQUIRE_DENIED(sessions.get(kiosk(mine_), theirs.value().id));
  QVERIFY(TrialRepository(*db_).list_for_session(therapist(), theirs.value().id).value().empty());
  REQUIRE_DENIED(sessions.finish(kiosk(mine_), theirs.value(), SessionStatus::kAborted));
  QVERIFY(sessions.finish(therapist(), theirs.value(), SessionStatus::kCompleted).ok());
}

void TestRoles::kiosk_answers_its_own_questionnaires_only() {
  QuestionnaireRepository q(*db_);
  QuestionnaireResponseData d;
  d.instrument = "sus";
  d.instrument_version = "1.0";
  for (int i = 1; i <= 10; ++i)
    d.answers["q" + std::to_string(i)] = 3;
  d.patient_id = other_;
  REQUIRE_DENIED(q.create(kiosk(mine_), d));
  d.patient_id = mine_;
  QVERIFY(q.create(kiosk(mine_), d).ok());
  REQUIRE_DENIED(q.list_for_patient(kiosk(mine_), other_));
  // The wording its patient reads: the clinic's imported definitions.
  QVERIFY(InstrumentDefinitionRepository(*db_).list(kiosk(mine_)).ok());
}

void TestRoles::kiosk_cannot_reach_clinical_records_or_audit() {
  AssessmentData a{mine_, "arat", "left", 20, kArat20, "1.0"};
  REQUIRE_DENIED(AssessmentRepository(*db_).create(kiosk(mine_), a));
  REQUIRE_DENIED(AssessmentRepository(*db_).list_for_patient(kiosk(mine_), mine_));
  REQUIRE_DENIED(AuditLog(*db_).list(kiosk(mine_)));
  REQUIRE_DENIED(AuditLog(*db_).list(therapist()));
}

void TestRoles::staff_reach_every_patient() {
  PatientRepository patients(*db_);
  auto list = patients.list(therapist());
  QVERIFY(list.ok());
  QCOMPARE(list.value().size(), std::size_t{2});
  QVERIFY(patients.get(therapist(), other_).ok());
  QVERIFY(AssessmentRepository(*db_)
              .create(therapist(), {other_, "arat", "left", 20, kArat20, "1.0"})
              .ok());
  QVERIFY(AuditLog(*db_).list(Principal::local_operator()).ok());
}

QTEST_GUILESS_MAIN(TestRoles)
#include "test_roles.moc"
