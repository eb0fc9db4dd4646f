# The executables. egoreach-cli is the stable command-line interface of SPEC section 8.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/egoreach/version.h @ONLY)

add_library(egoreach_cli_commands STATIC
  cli/argument_list.cpp
  cli/json_writer.cpp
  cli/commands/motion_options.cpp
  cli/commands/distort_command.cpp
  cli/commands/database_option.cpp
  cli/commands/db_command.cpp
  cli/commands/patients_command.cpp
  cli/commands/export_command.cpp
  cli/commands/demo_command.cpp
  cli/commands/retarget_command.cpp
  cli/commands/staircase_command.cpp
  cli/commands/metrics_command.cpp
  cli/commands/calibration_study_command.cpp
)
add_library(egoreach::cli_commands ALIAS egoreach_cli_commands)
target_include_directories(egoreach_cli_commands
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(egoreach_cli_commands PUBLIC egoreach::core)
target_link_libraries(egoreach_cli_commands PUBLIC egoreach::db)
egoreach_target_warnings(egoreach_cli_commands)

add_executable(egoreach-cli cli/main.cpp)
target_link_libraries(egoreach-cli PRIVATE egoreach::cli_commands)
egoreach_target_warnings(egoreach-cli)
