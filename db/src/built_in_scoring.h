#pragma once
// The scoring every stored score follows: the build's built-in definitions (an imported
// wording changes texts only, never scoring), loaded once per process. A repository scores
// the answers it is given itself and refuses a score that does not follow from them.

#include <map>
#include <string>

#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/instruments/scoring.h"
#include "egoreach/core/result.h"

namespace egoreach::db::detail {

// The built-in definition of `instrument` at `version`; `what` ("questionnaire", "clinical
// assessment") starts the errors, which name the instrument and the versions there are.
Result<const instruments::Instrument*> built_in_definition(const std::string& what,
                                                           const std::string& instrument,
                                                           const std::string& version);

// Every score of `given` must be one of `scored`'s and equal to it (to 1e-9, relative):
// the error names the score, the value given and the value the answers give.
Status check_given_scores(const std::string& where, const std::map<std::string, double>& given,
                          const instruments::ScoredAnswers& scored);

}  // namespace egoreach::db::detail
