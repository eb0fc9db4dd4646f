#pragma once
// An instrument as a FHIR R4 Questionnaire (canonical url kQuestionnaireUrlPrefix + id,
// with its version), the resource a QuestionnaireResponse of that instrument refers to
// ("<url>|<version>"). Items are integers with their range (the minValue and maxValue
// extensions); the response scale's anchors are a display item, an item's own anchors
// follow its text; the description says whose words the texts are, the citation and
// what of the instrument is unconfirmed; the copyright is the licence. Items a credit
// rule may fill are not required.

#include <string>

#include <QJsonObject>

#include "egoreach/core/instruments/instrument.h"

namespace egoreach::db {

inline constexpr const char* kQuestionnaireUrlPrefix = "urn:egoreach:questionnaire:";

// "urn:egoreach:questionnaire:sus|1.0"; without "|" when the version is unknown (rows
// stored before versions were recorded).
std::string questionnaire_canonical(const std::string& instrument, const std::string& version);

// Texts in `language` (English where untranslated); no "id" (the bundle gives it).
QJsonObject fhir_questionnaire(const instruments::Instrument& instrument,
                               const std::string& language = "en");

}  // namespace egoreach::db
