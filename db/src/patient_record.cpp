#include "egoreach/db/patient_record.h"

namespace egoreach::db {

Result<PatientRecord> load_patient_record(const Database& db, const Principal& who,
                                          std::int64_t patient_id) {
  if (Status s = require_staff(who, "export patient data"); !s)
    return make_error(s.error());
  PatientRecord record;
  auto patient = PatientRepository(db).get(who, patient_id);
  if (!patient)
    return make_error(patient.error());
  record.patient = std::move(patient).value();
  auto sessions = SessionRepository(db).list_for_patient(who, patient_id);
  if (!sessions)
    return make_error(sessions.error());
  record.sessions = std::move(sessions).value();
  auto trials = TrialRepository(db).list_for_patient(who, patient_id);
  if (!trials)
    return make_error(trials.error());
  record.trials = std::move(trials).value();
  auto questionnaires = QuestionnaireRepository(db).list_for_patient(who, patient_id);
  if (!questionnaires)
    return make_error(questionnaires.error());
  record.questionnaires = std::move(questionnaires).value();
  auto assessments = AssessmentRepository(db).list_for_patient(who, patient_id);
  if (!assessments)
    return make_error(assessments.error());
  record.assessments = std::move(assessments).value();
  auto staircases = StaircaseRunRepository(db).list_for_patient(who, patient_id);
  if (!staircases)
    return make_error(staircases.error());
  record.staircases = std::move(staircases).value();
  return record;
}

}  // namespace egoreach::db
