#pragma once
// The egoreach-cli subcommands. Each takes the arguments after its name and returns the
// process exit status; errors go to standard error, naming what and where.

#include <string>
#include <vector>

namespace egoreach::cli {

int run_distort_command(const std::vector<std::string>& args);
int run_retarget_command(const std::vector<std::string>& args);
int run_encode_command(const std::vector<std::string>& args);
int run_track_command(const std::vector<std::string>& args);
int run_db_command(const std::vector<std::string>& args);
int run_patients_command(const std::vector<std::string>& args);
int run_export_command(const std::vector<std::string>& args);
int run_export_motion_command(const std::vector<std::string>& args);
int run_demo_command(const std::vector<std::string>& args);
int run_staircase_command(const std::vector<std::string>& args);
int run_metrics_command(const std::vector<std::string>& args);
int run_calibration_study_command(const std::vector<std::string>& args);
int run_simulate_session_command(const std::vector<std::string>& args);
int run_instruments_command(const std::vector<std::string>& args);
int run_score_command(const std::vector<std::string>& args);

}  // namespace egoreach::cli
