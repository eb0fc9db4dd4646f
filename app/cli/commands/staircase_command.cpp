// egoreach-cli staircase: one staircase run interactively over a line protocol (SPEC
// section 8). Before each trial "trial <n> level <dB>" is printed and flushed, then one
// line "yes" or "no" is read from standard input; at the end "jnd <dB> se <dB> trials <n>",
// followed by " censored below" or " censored above" when the answers only bound the JND.
// Every run ends (levels in a finite range, a hard cap on trials, a stop when the answers
// keep pushing at a bound), and standard error says why it ended.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "egoreach/core/calibration/psi_method.h"
#include "egoreach/core/calibration/psychometric_fit.h"
#include "egoreach/core/calibration/staircase.h"
#include "egoreach/core/io/excerpt.h"

namespace egoreach::cli {

namespace {

using calibration::Answer;

constexpr const char* kUpdownOnly[] = {"start",          "steps",        "n-up",       "n-down",
                                       "stop-reversals", "stop",         "jnd-last-k", "estimate",
                                       "max-trials",     "stop-at-bound"};
constexpr const char* kPsiOnly[] = {"stop-ci-width"};

int fail_usage(const std::string& message) {
  std::fprintf(stderr, "egoreach-cli staircase: %s\n", message.c_str());
  return 2;
}

int fail_run(const std::string& message) {
  std::fprintf(stderr, "egoreach-cli staircase: %s\n", message.c_str());
  return 1;
}

// Shortest text that reads back as the value to 1e-6 dB ("8.25", "9", "nan", "inf").
std::string format_db(double value) {
  if (std::isnan(value))
    return "nan";
  if (std::isinf(value))
    return value > 0.0 ? "inf" : "-inf";
  const double rounded = std::round(value * 1e6) / 1e6;
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", rounded == 0.0 ? 0.0 : rounded);
  return text;
}

Result<std::vector<double>> parse_steps(const std::string& text) {
  std::vector<double> steps;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size()) {
      return make_error("option --steps expects numbers separated by commas, got '" + text + "'");
    }
    steps.push_back(value);
    begin = end + 1;
  }
  return steps;
}

// An answer is a word: a line longer than this is refused as soon as it is read that far,
// so that no input (a pipe from /dev/zero) makes the run hold more.
constexpr std::size_t kMaxAnswerBytes = 256;

// Prints the trial line, flushes it, and reads the answer line.
Result<Answer> ask(int trial, double level_db) {
  std::printf("trial %d level %s\n", trial, format_db(level_db).c_str());
  std::fflush(stdout);
  std::string line;
  int c = 0;
  while ((c = std::getchar()) != EOF && c != '\n') {
    if (line.size() == kMaxAnswerBytes) {
      return make_error("trial " + std::to_string(trial) + ": the answer line is longer than " +
                        std::to_string(kMaxAnswerBytes) +
                        " bytes (expected 'yes' or 'no'): " + excerpt(line));
    }
    line += static_cast<char>(c);
  }
  if (c == EOF && line.empty()) {
    return make_error("standard input closed before the answer to trial " + std::to_string(trial) +
                      " (expected a line 'yes' or 'no')");
  }
  const auto first = line.find_first_not_of(" \t\r");
  const auto last = line.find_last_not_of(" \t\r");
  std::string word = first == std::string::npos ? "" : line.substr(first, last - first + 1);
  for (char& ch : word)
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (word == "yes")
    return Answer::yes;
  if (word == "no")
    return Answer::no;
  return make_error("trial " + std::to_string(trial) + ": expected 'yes' or 'no', got " +
                    excerpt(line));
}

// The jnd line on standard output; for a censored estimate, the reason on standard error.
void print_result(const calibration::JndEstimate& jnd) {
  const bool censored = jnd.censoring != calibration::Censoring::none;
  if (censored) {
    std::fprintf(stderr,
                 "egoreach-cli staircase: the answers do not locate the JND: it lies %s %s dB "
                 "(censored; %s)\n",
                 calibration::to_string(jnd.censoring), format_db(jnd.jnd_db).c_str(),
                 jnd.censoring == calibration::Censoring::below
                     ? "the distortion was noticed down to there"
                     : "the distortion went unnoticed up to there");
  }
  std::printf("jnd %s se %s trials %d%s%s\n", format_db(jnd.jnd_db).c_str(),
              format_db(jnd.se_db).c_str(), jnd.trials, censored ? " censored " : "",
              censored ? calibration::to_string(jnd.censoring) : "");
  std::fflush(stdout);
}

void print_end(const std::string& why) {
  std::fprintf(stderr, "egoreach-cli staircase: ended: %s\n", why.c_str());
}

Result<double> number_or(const ArgumentList& list, const char* name, double fallback) {
  if (!list.has(name))
    return fallback;
  return list.number(name);
}

Result<int> integer_or(const ArgumentList& list, const char* name, int fallback) {
  if (!list.has(name))
    return fallback;
  return list.integer(name);
}

int run_updown(const ArgumentList& list) {
  calibration::StaircaseConfig config = calibration::thesis_staircase_config(9.0);
  const Result<double> start = number_or(list, "start", config.start_db);
  const Result<double> min = number_or(list, "min", config.min_db);
  const Result<double> max = number_or(list, "max", config.max_db);
  const Result<int> n_up = integer_or(list, "n-up", config.n_up);
  const Result<int> n_down = integer_or(list, "n-down", config.n_down);
  const Result<int> stop_reversals = integer_or(list, "stop-reversals", config.stop_reversals);
  const Result<int> stop_trials = integer_or(list, "stop-trials", config.stop_trials);
  const Result<int> last_k = integer_or(list, "jnd-last-k", 4);
  const Result<int> max_trials = integer_or(list, "max-trials", config.max_trials);
  const Result<int> stop_at_bound = integer_or(list, "stop-at-bound", config.stop_at_bound);
  for (const auto* r : {&start, &min, &max}) {
    if (!*r)
      return fail_usage(r->error());
  }
  for (const auto* r :
       {&n_up, &n_down, &stop_reversals, &stop_trials, &last_k, &max_trials, &stop_at_bound}) {
    if (!*r)
      return fail_usage(r->error());
  }
  config.start_db = start.value();
  config.min_db = min.value();
  config.max_db = max.value();
  config.n_up = n_up.value();
  config.n_down = n_down.value();
  config.stop_reversals = stop_reversals.value();
  config.stop_trials = stop_trials.value();
  config.max_trials = max_trials.value();
  config.stop_at_bound = stop_at_bound.value();
  if (const auto steps_text = list.value("steps")) {
    Result<std::vector<double>> steps = parse_steps(*steps_text);
    if (!steps)
      return fail_usage(steps.error());
    config.step_sizes_db = steps.value();
  }
  const std::string stop = list.value("stop").value_or("any");
  if (stop == "any") {
    config.stop = calibration::StopRule::any;
  } else if (stop == "all") {
    config.stop = calibration::StopRule::all;
  } else {
    return fail_usage("option --stop expects 'any' or 'all', got '" + stop + "'");
  }
  const std::string estimate = list.value("estimate").value_or("reversals");
  if (estimate != "reversals" && estimate != "fit") {
    return fail_usage("option --estimate expects 'reversals' or 'fit', got '" + estimate + "'");
  }
  if (estimate == "fit" && list.has("jnd-last-k")) {
    return fail_usage("option --jnd-last-k applies to --estimate reversals, not fit");
  }
  if (last_k.value() < 1)
    return fail_usage("option --jnd-last-k must be at least 1");
  if (Status status = calibration::validate(config); !status)
    return fail_usage(status.error());
  if (estimate == "reversals" && config.n_up != config.n_down) {
    std::fprintf(stderr,
                 "egoreach-cli staircase: note: with n-up != n-down the reversals converge "
                 "where P(no) != 0.5; --estimate fit reports the P(no) = 0.5 level\n");
  }

  calibration::UpDownStaircase staircase = calibration::UpDownStaircase::create(config).value();
  int trial = 0;
  while (!staircase.finished()) {
    const Result<Answer> answer = ask(++trial, staircase.current_level_db());
    if (!answer)
      return fail_run(answer.error());
    staircase.record(answer.value());
  }
  print_end(calibration::describe_end(staircase));
  if (estimate == "reversals") {
    const Result<calibration::JndEstimate> jnd =
        calibration::estimate_from_reversals(staircase, last_k.value());
    if (!jnd)
      return fail_run(jnd.error());
    print_result(jnd.value());
    return 0;
  }
  std::vector<calibration::LevelAnswer> data;
  for (const auto& t : staircase.trials())
    data.push_back({t.level_db, t.answer});
  const Result<calibration::PsychometricFit> fit =
      calibration::fit_psychometric(data, calibration::FitOptions{});
  if (!fit)
    return fail_run(fit.error());
  print_result(fit.value().jnd());
  return 0;
}

int run_psi(const ArgumentList& list) {
  calibration::PsiConfig config;
  const Result<double> min = number_or(list, "min", config.min_db);
  const Result<double> max = number_or(list, "max", config.max_db);
  const Result<int> stop_trials = integer_or(list, "stop-trials", config.stop_trials);
  const Result<double> ci_width = number_or(list, "stop-ci-width", config.stop_ci_width_db);
  for (const auto* r : {&min, &max, &ci_width}) {
    if (!*r)
      return fail_usage(r->error());
  }
  if (!stop_trials)
    return fail_usage(stop_trials.error());
  config.min_db = min.value();
  config.max_db = max.value();
  config.stop_trials = stop_trials.value();
  config.stop_ci_width_db = ci_width.value();
  if (Status status = calibration::validate(config); !status)
    return fail_usage(status.error());

  calibration::PsiStaircase psi = calibration::PsiStaircase::create(config).value();
  int trial = 0;
  while (!psi.finished()) {
    const Result<Answer> answer = ask(++trial, psi.current_level_db());
    if (!answer)
      return fail_run(answer.error());
    psi.record(answer.value());
  }
  const calibration::PsiEstimate estimate = psi.estimate();
  char why[160];
  if (estimate.trials >= config.stop_trials) {
    std::snprintf(why, sizeof why, "%d trials (--stop-trials)", estimate.trials);
  } else {
    std::snprintf(why, sizeof why,
                  "the credible interval narrowed to %s dB after %d trials (--stop-ci-width %s)",
                  format_db(estimate.ci_high_db - estimate.ci_low_db).c_str(), estimate.trials,
                  format_db(config.stop_ci_width_db).c_str());
  }
  print_end(why);
  print_result(estimate.jnd());
  return 0;
}

}  // namespace

int run_staircase_command(const std::vector<std::string>& args) {
  OptionSpec spec;
  spec.valued = {"method",     "start",    "steps",          "n-up",        "n-down",
                 "min",        "max",      "stop-reversals", "stop-trials", "stop",
                 "jnd-last-k", "estimate", "stop-ci-width",  "max-trials",  "stop-at-bound"};
  const Result<ArgumentList> parsed = ArgumentList::parse("staircase", args, spec);
  if (!parsed)
    return fail_usage(parsed.error());
  const ArgumentList& list = parsed.value();
  if (!list.positional().empty()) {
    return fail_usage("unexpected argument '" + list.positional().front() + "'");
  }
  const std::string method = list.value("method").value_or("updown");
  if (method == "updown") {
    for (const char* name : kPsiOnly) {
      if (list.has(name))
        return fail_usage(std::string("option --") + name + " applies to --method psi only");
    }
    return run_updown(list);
  }
  if (method == "psi") {
    for (const char* name : kUpdownOnly) {
      if (list.has(name))
        return fail_usage(std::string("option --") + name + " applies to --method updown only");
    }
    return run_psi(list);
  }
  return fail_usage("option --method expects 'updown' or 'psi', got '" + method + "'");
}

}  // namespace egoreach::cli
