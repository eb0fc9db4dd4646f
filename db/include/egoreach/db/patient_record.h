#pragma once
// Everything stored about one patient, read at once for the exports (CSV, FHIR): the
// patient, their sessions and trials, questionnaire responses, clinical assessments and
// staircase runs. Staff only, like every export.

#include <cstdint>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/database.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/principal.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"

namespace egoreach::db {

struct PatientRecord {
  Patient patient;
  std::vector<Session> sessions;
  std::vector<Trial> trials;
  std::vector<QuestionnaireResponse> questionnaires;
  std::vector<Assessment> assessments;
  std::vector<StaircaseRun> staircases;
};

Result<PatientRecord> load_patient_record(const Database& db, const Principal& who,
                                          std::int64_t patient_id);

}  // namespace egoreach::db
