// The urg_emulator executable: --help, argument errors, stdin commands, the
// symlink it creates and removes.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "../common/shell_run.h"
#include "urg_test_util.h"

namespace bayes_imitation {
namespace urg {
namespace {

const std::string kEmulator = URG_EMULATOR_PATH;

using testing_util::RunShell;

TEST(UrgEmulatorMainTest, HelpExitsZero) {
  std::string out;
  EXPECT_EQ(RunShell(kEmulator + " --help", &out), 0);
  EXPECT_NE(out.find("Usage: urg_emulator"), std::string::npos) << out;
  EXPECT_NE(out.find("disconnect [S]"), std::string::npos) << out;
}

TEST(UrgEmulatorMainTest, BadArgumentsExitNonZeroWithAMessage) {
  std::string out;
  EXPECT_EQ(RunShell(kEmulator + " --bogus", &out), 2);
  EXPECT_NE(out.find("unknown argument '--bogus'"), std::string::npos) << out;
  EXPECT_EQ(RunShell(kEmulator + " --period fast", &out), 2);
  EXPECT_NE(out.find("--period: 'fast' is not a positive number"), std::string::npos) << out;
  EXPECT_EQ(RunShell(kEmulator + " --link", &out), 2);
  EXPECT_NE(out.find("--link needs a value"), std::string::npos) << out;
  EXPECT_EQ(RunShell(kEmulator + " --world /nonexistent/w.yaml", &out), 1);
  EXPECT_NE(out.find("/nonexistent/w.yaml"), std::string::npos) << out;
}

TEST(UrgEmulatorMainTest, RunsCommandsFromStdinAndCleansUp) {
  TempDir dir;
  const std::string link = dir.path() + "/urg";
  std::string out;
  // Commands arrive on stdin; the sleeps only give the emulator time to act,
  // nothing is asserted about how fast it does.
  const std::string script = "(sleep 0.5; echo 'garbage 1'; echo 'explode'; sleep 0.5; echo quit)";
  EXPECT_EQ(RunShell(script + " | " + kEmulator + " --link " + link + " __name:=urg_emulator", &out), 0)
      << out;
  EXPECT_NE(out.find("urg_emulator: device /dev/pts/"), std::string::npos) << out;
  EXPECT_NE(out.find("linked at " + link), std::string::npos) << out;
  EXPECT_NE(out.find("injected garbage"), std::string::npos) << out;
  EXPECT_NE(out.find("unknown command 'explode'"), std::string::npos) << out;
  EXPECT_NE(::access(link.c_str(), F_OK), 0) << "symlink left behind";
}

TEST(UrgEmulatorMainTest, ControlFifoAcceptsCommandsAndIsRemoved) {
  TempDir dir;
  const std::string link = dir.path() + "/urg";
  const std::string fifo = dir.path() + "/control";
  const std::string log = dir.path() + "/log";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    const int null = ::open("/dev/null", O_RDONLY);
    ::dup2(null, 0);  // stdin at end-of-file, as under roslaunch
    ::execl(kEmulator.c_str(), kEmulator.c_str(), "--link", link.c_str(), "--control",
            fifo.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Opening for writing succeeds once the emulator holds the FIFO open.
  int fd = -1;
  ASSERT_TRUE(WaitUntil([&] {
    fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    return fd >= 0;
  }));
  const std::string command = "bad_checksum 2\n";
  ASSERT_EQ(::write(fd, command.data(), command.size()), static_cast<ssize_t>(command.size()));
  ::close(fd);
  auto log_text = [&] {
    std::string text;
    FILE* f = std::fopen(log.c_str(), "r");
    if (f == nullptr) return text;
    char buffer[512];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) text.append(buffer, n);
    std::fclose(f);
    return text;
  };
  EXPECT_TRUE(WaitUntil([&] { return log_text().find("injected bad_checksum") != std::string::npos; }))
      << log_text();
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_NE(::access(fifo.c_str(), F_OK), 0) << "FIFO left behind";
  EXPECT_NE(::access(link.c_str(), F_OK), 0) << "symlink left behind";
}

}  // namespace
}  // namespace urg
}  // namespace bayes_imitation
