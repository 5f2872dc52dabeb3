#ifndef BAYES_IMITATION_TEST_CORE_TOOL_TEST_FIXTURE_H_
#define BAYES_IMITATION_TEST_CORE_TOOL_TEST_FIXTURE_H_

// The fixture of the tests that run the tools as a user does
// (core_tools_test, tool_safety_test): a fresh folder, and commands through sh
// with stdout and stderr apart.
#include <string>

#include <gtest/gtest.h>

#include "../common/shell_run.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace testing_util {

using ToolRun = ShellRun;

class ToolTest : public ::testing::Test {
 protected:
  // Runs `command` through sh (so tests may set ulimit or traps first).
  ToolRun Shell(const std::string& command) { return RunShell(command, dir_.File("stderr.txt")); }

  TempDir dir_;
};

}  // namespace testing_util
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_CORE_TOOL_TEST_FIXTURE_H_
