#include <cstdio>

#include "cli/commands/commands.h"

namespace egoreach::cli {

int run_distort_command(const std::vector<std::string>&) {
  std::fprintf(stderr, "distort: not built yet\n");
  return 1;
}
int run_retarget_command(const std::vector<std::string>&) {
  std::fprintf(stderr, "retarget: not built yet\n");
  return 1;
}

}  // namespace egoreach::cli
