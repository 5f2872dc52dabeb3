// The arcos_emulator executable: --help, argument errors, stdin commands for
// both emulated devices, the symlinks it creates and removes.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "../common/shell_run.h"
#include "arcos_test_util.h"

namespace bayes_imitation {
namespace arcos {
namespace {

const std::string kEmulator = ARCOS_EMULATOR_PATH;

using testing_util::RunShell;

TEST(ArcosEmulatorMainTest, HelpExitsZero) {
  std::string out;
  EXPECT_EQ(RunShell(kEmulator + " --help", &out), 0);
  EXPECT_NE(out.find("Usage: arcos_emulator"), std::string::npos) << out;
  EXPECT_NE(out.find("--urg-link PATH"), std::string::npos) << out;
  EXPECT_NE(out.find("disconnect [S]"), std::string::npos) << out;
}

TEST(ArcosEmulatorMainTest, BadArgumentsExitNonZeroWithAMessage) {
  std::string out;
  const std::string world = " --world " + SourcePath("worlds/box.yaml");
  EXPECT_EQ(RunShell(kEmulator + " --bogus", &out), 2);
  EXPECT_NE(out.find("unknown argument '--bogus'"), std::string::npos) << out;
  EXPECT_EQ(RunShell(kEmulator, &out), 2);
  EXPECT_NE(out.find("--world is required"), std::string::npos) << out;
  EXPECT_EQ(RunShell(kEmulator + world + " --boot-x 40000", &out), 2);
  EXPECT_NE(out.find("--boot-x: '40000' is not an integer in 0..32767"), std::string::npos) << out;
  EXPECT_EQ(RunShell(kEmulator + world + " --period 0", &out), 2);
  EXPECT_EQ(RunShell(kEmulator + world + " --urg-control /tmp/x", &out), 2);
  EXPECT_NE(out.find("--urg-control needs --urg-link"), std::string::npos) << out;
  EXPECT_EQ(RunShell(kEmulator + " --world /nonexistent/w.yaml", &out), 1);
  EXPECT_NE(out.find("/nonexistent/w.yaml"), std::string::npos) << out;
  // A robot file without the arcos block names the file and the block.
  EXPECT_EQ(RunShell(kEmulator + world + " --robot " + SourcePath("package.xml"), &out), 1);
  EXPECT_NE(out.find("package.xml"), std::string::npos) << out;
}

TEST(ArcosEmulatorMainTest, BothDevicesCommandsFromStdinAndCleanUp) {
  char pattern[] = "/tmp/arcos_main_test_XXXXXX";
  const std::string dir = ::mkdtemp(pattern);
  const std::string link = dir + "/p3dx", urg = dir + "/urg";
  std::string out;
  const std::string script =
      "(sleep 1; echo 'truncate 2'; echo 'explode'; sleep 0.5; echo quit)";
  EXPECT_EQ(RunShell(script + " | " + kEmulator + " --world " + SourcePath("worlds/box.yaml") +
                         " --link " + link + " --urg-link " + urg + " __name:=arcos_emulator",
                     &out),
            0)
      << out;
  EXPECT_NE(out.find("arcos_emulator: device /dev/pts/"), std::string::npos) << out;
  EXPECT_NE(out.find("linked at " + link), std::string::npos) << out;
  EXPECT_NE(out.find("URG device /dev/pts/"), std::string::npos) << out;
  EXPECT_NE(out.find("injected truncate"), std::string::npos) << out;
  EXPECT_NE(out.find("unknown command 'explode'"), std::string::npos) << out;
  EXPECT_NE(::access(link.c_str(), F_OK), 0) << "symlink left behind";
  EXPECT_NE(::access(urg.c_str(), F_OK), 0) << "URG symlink left behind";
  ::rmdir(dir.c_str());
}

}  // namespace
}  // namespace arcos
}  // namespace bayes_imitation
