// Every node and the teleop script print their usage on --help and exit 0,
// before contacting a ROS master (none runs in this test: ROS_MASTER_URI points
// at a closed port, so a node that tried to register would hang or fail).
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "../common/shell_run.h"

namespace {

struct Result {
  int exit_code = -1;
  std::string output;
};

Result RunWithTimeout(const std::string& command) {
  Result result;
  result.exit_code = bayes_imitation::testing_util::RunShell(
      "ROS_MASTER_URI=http://127.0.0.1:1 timeout 10 " + command, &result.output);
  return result;
}

void ExpectUsage(const std::string& command, const std::string& must_mention) {
  const Result result = RunWithTimeout(command + " --help");
  EXPECT_EQ(result.exit_code, 0) << command << "\n" << result.output;
  EXPECT_NE(result.output.find("sage: rosrun bayes_imitation"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find(must_mention), std::string::npos) << result.output;
}

TEST(NodeHelpTest, CellNode) { ExpectUsage(CELL_NODE_PATH, "cell_description"); }
TEST(NodeHelpTest, SimNode) { ExpectUsage(SIM_NODE_PATH, "_world:="); }
TEST(NodeHelpTest, ImitationNode) { ExpectUsage(IMITATION_NODE_PATH, "_mode:=learn|run"); }
TEST(NodeHelpTest, UrgDriverNode) { ExpectUsage(URG_DRIVER_NODE_PATH, "serial_port"); }
TEST(NodeHelpTest, P3dxBaseNode) { ExpectUsage(P3DX_BASE_NODE_PATH, "cmd_vel_timeout"); }
TEST(NodeHelpTest, TeleopKeyboard) {
  ExpectUsage(std::string("/usr/bin/python3 ") + TELEOP_KEYBOARD_PATH, "_key_timeout:=");
}

}  // namespace
