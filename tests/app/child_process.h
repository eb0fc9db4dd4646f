#pragma once
// Runs one of the built executables as a child process with its address space capped
// (RLIMIT_AS: a regression that allocates without bound fails fast instead of exhausting the
// machine) and a time limit, and reports its exit, its output and its peak resident memory
// (ru_maxrss from wait4), so tests can check that a command's memory stays bounded on
// hostile input.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "../core/support/file_fixtures.h"

namespace egoreach::test {

struct ChildRun {
  int exit_code = -1;  // -1 when the child did not exit normally
  int signal = 0;      // the signal that ended it, if any
  bool timed_out = false;
  std::string out, err;
  long long peak_resident_bytes = 0;
};

// `program` in EGOREACH_BIN_DIR; standard input is /dev/null.
inline ChildRun run_child(const std::string& program, const std::vector<std::string>& args,
                          long long address_space_bytes = 2LL << 30, int timeout_s = 120) {
  const std::string path = std::string(EGOREACH_BIN_DIR) + "/" + program;
  std::vector<std::string> storage{path};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  char out_name[] = "/tmp/egoreach-child-out-XXXXXX";
  char err_name[] = "/tmp/egoreach-child-err-XXXXXX";
  const int out_fd = ::mkstemp(out_name);
  const int err_fd = ::mkstemp(err_name);
  const int in_fd = ::open("/dev/null", O_RDONLY);
  ChildRun run;
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls until exec.
    rlimit limit{static_cast<rlim_t>(address_space_bytes),
                 static_cast<rlim_t>(address_space_bytes)};
    ::setrlimit(RLIMIT_AS, &limit);
    ::dup2(in_fd, 0);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    ::execv(path.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(in_fd);
  ::close(out_fd);
  ::close(err_fd);
  int status = 0;
  rusage usage{};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (::wait4(pid, &status, WNOHANG, &usage) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      run.timed_out = true;
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status))
    run.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status))
    run.signal = WTERMSIG(status);
  run.peak_resident_bytes = static_cast<long long>(usage.ru_maxrss) * 1024;  // KiB on Linux
  run.out = file_content(out_name);
  run.err = file_content(err_name);
  ::unlink(out_name);
  ::unlink(err_name);
  return run;
}

}  // namespace egoreach::test
