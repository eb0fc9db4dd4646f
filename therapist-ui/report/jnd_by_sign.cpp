#include "report/jnd_by_sign.h"

#include <cmath>

namespace egoreach::ui {

std::pair<SignFit, SignFit> fit_by_sign(const db::StaircaseRunData& run) {
  SignFit amplify, hinder;
  for (const db::StaircaseStep& step : run.steps) {
    // The answer "no" is a noticed distortion (staircase_runs.h: answered_yes = noticed).
    const calibration::LevelAnswer answer{std::abs(step.level_db), step.answered_yes
                                                                       ? calibration::Answer::no
                                                                       : calibration::Answer::yes};
    if (step.level_db >= 0.0)
      amplify.answers.push_back(answer);
    if (step.level_db <= 0.0)
      hinder.answers.push_back(answer);
  }
  for (SignFit* s : {&amplify, &hinder}) {
    if (s->answers.empty())
      continue;
    auto fit = calibration::fit_psychometric(s->answers, calibration::FitOptions{});
    if (fit)
      s->fit = fit.value();
  }
  return {amplify, hinder};
}

}  // namespace egoreach::ui
