// egoreach-cli: the command-line interface for scripts, researchers and integration
// tests (SPEC section 8). Its commands and their outputs are a stable interface.

#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "cli/commands/commands.h"
#include "egoreach/version.h"

namespace {

using Command = std::function<int(const std::vector<std::string>&)>;

const std::map<std::string, std::pair<Command, const char*>>& command_table() {
  using namespace egoreach::cli;
  static const std::map<std::string, std::pair<Command, const char*>> table = {
      {"distort", {run_distort_command, "distort a BVH file egocentrically"}},
      {"retarget", {run_retarget_command, "retarget a BVH file onto another character"}},
      {"encode", {run_encode_command, "egocentric coordinates of a BVH file's frames as JSON"}},
      {"track",
       {run_track_command,
        "rebuild a BVH file's upper body from its headset and controller poses"}},
      {"db", {run_db_command, "init, check, back up or restore the clinical database"}},
      {"patients", {run_patients_command, "list the patients of a database"}},
      {"export", {run_export_command, "export a patient as CSV or a FHIR R4 bundle"}},
      {"export-motion", {run_export_motion_command, "write a trial's recorded motion as BVH"}},
      {"demo", {run_demo_command, "fill a database with a demonstration clinic"}},
      {"staircase", {run_staircase_command, "run one JND staircase over stdin/stdout"}},
      {"metrics", {run_metrics_command, "kinematic metrics of a reach from a t,x,y,z CSV"}},
      {"calibration-study",
       {run_calibration_study_command, "compare JND estimators on simulated patients"}},
      {"simulate-session",
       {run_simulate_session_command, "play a whole session headlessly with a simulated patient"}},
      {"instruments",
       {run_instruments_command, "list the questionnaires and clinical scales, import a wording"}},
      {"score", {run_score_command, "score one instrument's answers as JSON"}},
  };
  return table;
}

void print_usage(std::FILE* out) {
  std::fprintf(out, "usage: egoreach-cli --version | <command> [options]\ncommands:\n");
  for (const auto& [name, entry] : command_table()) {
    std::fprintf(out, "  %-18s %s\n", name.c_str(), entry.second);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(true);
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string first = argv[1];
  if (first == "--version") {
    std::printf("egoreach %s\n", egoreach::kVersion);
    return 0;
  }
  if (first == "--help" || first == "-h") {
    print_usage(stdout);
    return 0;
  }
  const auto& table = command_table();
  const auto it = table.find(first);
  if (it == table.end()) {
    std::fprintf(stderr, "egoreach-cli: unknown command '%s'\n", first.c_str());
    print_usage(stderr);
    return 2;
  }
  return it->second.first(std::vector<std::string>(argv + 2, argv + argc));
}
