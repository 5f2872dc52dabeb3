#ifndef BAYES_IMITATION_TEST_COMMON_SHELL_RUN_H_
#define BAYES_IMITATION_TEST_COMMON_SHELL_RUN_H_

// Runs an executable of the package the way a user does, through sh, for the
// tests of the tools, the emulators and the nodes' --help (one copy of the
// popen loop they all had).
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace bayes_imitation {
namespace testing_util {

struct ShellRun {
  int status = -1;  // the exit code; -1 when killed by a signal or not started
  std::string out;  // stdout (and stderr without err_path)
  std::string err;  // stderr, with err_path
};

// Runs `command` with sh. With `err_path`, stderr goes to that file and
// comes back in err; without, it is merged into out.
inline ShellRun RunShell(const std::string& command, const std::string& err_path = "") {
  ShellRun run;
  const std::string line =
      "(" + command + ") " + (err_path.empty() ? std::string("2>&1") : "2>" + err_path);
  FILE* pipe = ::popen(line.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) run.out.append(buffer, n);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (!err_path.empty()) {
    std::ifstream in(err_path);
    std::stringstream text;
    text << in.rdbuf();
    run.err = text.str();
  }
  return run;
}

// The same with stdout and stderr together in *output; returns the exit code.
inline int RunShell(const std::string& command, std::string* output) {
  ShellRun run = RunShell(command);
  *output = std::move(run.out);
  return run.status;
}

}  // namespace testing_util
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_COMMON_SHELL_RUN_H_
