#pragma once
// FHIR R4 export of one patient: a Bundle of type "collection" holding the Patient, a
// Procedure per session, Observations (JND, gain, kinematic metrics, questionnaire and
// clinical scores; UCUM units), a QuestionnaireResponse per questionnaire and per
// clinical assessment's item scores, and the Questionnaire of each instrument they
// answer (fhir_questionnaire.h; with the texts the clinic imported). Codes of
// our own measures come from the local code system kEgoReachCodeSystem, documented in
// docs/database.md. Pseudonymised unless `identified`: no name, birth year only.

#include <cstdint>
#include <string>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

inline constexpr const char* kEgoReachCodeSystem = "urn:egoreach:codesystem:measures";
inline constexpr const char* kEgoReachPseudonymSystem = "urn:egoreach:patient-pseudonym";
inline constexpr const char* kUcumSystem = "http://unitsofmeasure.org";

// The bundle as JSON text (indented).
Result<std::string> export_patient_fhir(const Database& db, const Principal& who,
                                        std::int64_t patient_id, bool identified = false);

}  // namespace egoreach::db
