// ros/node_params: the parameter reader every node uses, and each node's
// exit code 2 with a message naming a bad parameter.
#include "bayes_imitation/ros/node_params.h"

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "test/ros/imitation_test_util.h"
#include "rostest_main.h"

namespace bayes_imitation {
namespace {

using testing::NodeProcess;
using testing::TempPath;

std::string ErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(ParamReaderTest, DefaultsTypesAndRanges) {
  ros::NodeHandle nh("/param_reader_test");
  nh.setParam("name", std::string("box"));
  nh.setParam("count", 3);
  nh.setParam("rate", 2);  // an integer is a number too
  nh.setParam("flag", true);
  nh.setParam("negative", -0.5);
  const ParamReader p(nh);
  EXPECT_EQ(p.String("name", "x"), "box");
  EXPECT_EQ(p.String("unset", "x"), "x");
  EXPECT_EQ(p.Int("count", 0, 0, 5), 3);
  EXPECT_DOUBLE_EQ(p.Number("rate", 1.0, NumberRange::kPositive), 2.0);
  EXPECT_TRUE(p.Bool("flag", false));
  EXPECT_FALSE(p.OptionalNumber("unset"));
  EXPECT_DOUBLE_EQ(*p.OptionalNumber("negative"), -0.5);
  EXPECT_EQ(p.Choice<int>("name", "a", {{"a", 1}, {"box", 2}}), 2);

  EXPECT_EQ(ErrorOf([&] { p.Int("name", 0); }), "parameter /param_reader_test/name: expected an integer");
  EXPECT_EQ(ErrorOf([&] { p.Bool("count", false); }), "parameter /param_reader_test/count: expected true or false");
  EXPECT_EQ(ErrorOf([&] { p.String("count", ""); }), "parameter /param_reader_test/count: expected a string");
  EXPECT_EQ(ErrorOf([&] { p.Int("count", 0, 4); }), "parameter /param_reader_test/count: 3 must be >= 4");
  EXPECT_EQ(ErrorOf([&] { p.Int("count", 0, 0, 2); }), "parameter /param_reader_test/count: 3 must be in [0, 2]");
  EXPECT_EQ(ErrorOf([&] { p.Number("negative", 0.0, NumberRange::kNonNegative); }),
            "parameter /param_reader_test/negative: -0.5 must be >= 0");
  EXPECT_EQ(ErrorOf([&] { p.Number("negative", 0.0, NumberRange::kPositive); }),
            "parameter /param_reader_test/negative: -0.5 must be > 0");
  EXPECT_EQ(ErrorOf([&] { p.Choice<int>("name", "a", {{"a", 1}, {"b", 2}}); }),
            "parameter /param_reader_test/name: 'box' is not a or b");
}

struct BadParameter {
  const char* binary;
  std::vector<std::string> args;
  const char* named;  // what the message must contain
};

TEST(NodeParamsTest, EveryNodeExitsWithCodeTwoNamingTheBadParameter) {
  const std::vector<BadParameter> cases = {
      {CELL_NODE_PATH, {"__name:=bad_cell", "_feature_model:=fancy"}, "/bad_cell/feature_model: unknown feature model 'fancy'"},
      {SIM_NODE_PATH, {"__name:=bad_sim", "_seed:=-3"}, "/bad_sim/seed: -3 must be >= 0"},
      {SIM_NODE_PATH, {"__name:=bad_sim_rate", "_odom_rate:=fast"}, "/bad_sim_rate/odom_rate: expected a number"},
      {SIM_NODE_PATH, {"__name:=bad_sim_origin", "_odometry_origin:=odom"},
       "/bad_sim_origin/odometry_origin: 'odom' is not world or start"},
      {SIM_NODE_PATH, {"__name:=bad_sim_scale", "_odometry_scale_error:=150"},
       "/bad_sim_scale/odometry_scale_error: must be in (-100, 100) percent"},
      {URG_DRIVER_NODE_PATH, {"__name:=bad_urg", "_serial_baud:=fast"}, "/bad_urg/serial_baud: expected an integer"},
      {P3DX_BASE_NODE_PATH, {"__name:=bad_p3dx", "_baud:=fast"}, "/bad_p3dx/baud: expected an integer"},
      {P3DX_BASE_NODE_PATH, {"__name:=bad_p3dx_period", "_diagnostics_period:=0"}, "/bad_p3dx_period/diagnostics_period: 0 must be > 0"},
      {IMITATION_NODE_PATH, {"__name:=bad_imitation", "_mode:=fly"}, "/bad_imitation/mode: 'fly' is not learn or run"},
      {IMITATION_NODE_PATH,
       {"__name:=bad_imitation_timeout", "_mode:=learn", "_scan_timeout:=0", "_log:=" + TempPath("bad.log")},
       "/bad_imitation_timeout/scan_timeout: 0 must be > 0"},
  };
  for (const BadParameter& c : cases) {
    NodeProcess node(c.binary, c.args, TempPath("bad_param.out"));
    EXPECT_EQ(node.WaitForExit(20.0), kBadParameterExit) << c.binary << "\n" << node.Output();
    EXPECT_NE(node.Output().find(c.named), std::string::npos) << c.named << "\n" << node.Output();
  }
}

// sim_node's odometry as a real robot's (issue 17): with ~odometry_origin
// start the first odom reads (0, 0, 0) while the robot stands at the box
// world's start (2 m, 1.5 m, 0) in ground truth; world (the default) reads
// the start itself.
TEST(NodeParamsTest, SimNodeOdometryOriginStartReadsZeroAtTheStart) {
  for (const std::string origin : {"start", "world"}) {
    SCOPED_TRACE(origin);
    NodeProcess node(SIM_NODE_PATH, {"__name:=origin_sim", "__ns:=origin_" + origin, "_world:=box",
                                     "_odometry_origin:=" + origin}, TempPath("origin_sim.out"));
    ros::NodeHandle nh;
    std::optional<nav_msgs::Odometry> odom, truth;
    ros::Subscriber odom_sub = nh.subscribe<nav_msgs::Odometry>(
        "/origin_" + origin + "/odom", 10, [&](const nav_msgs::Odometry::ConstPtr& m) { if (!odom) odom = *m; });
    ros::Subscriber truth_sub = nh.subscribe<nav_msgs::Odometry>(
        "/origin_" + origin + "/ground_truth", 10,
        [&](const nav_msgs::Odometry::ConstPtr& m) { if (!truth) truth = *m; });
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while ((!odom || !truth) && ros::WallTime::now() < deadline) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
    ASSERT_TRUE(odom && truth) << node.Output();
    EXPECT_NEAR(truth->pose.pose.position.x, 2.0, 1e-3);
    EXPECT_NEAR(truth->pose.pose.position.y, 1.5, 1e-3);
    EXPECT_NEAR(odom->pose.pose.position.x, origin == "start" ? 0.0 : 2.0, 1e-3);
    EXPECT_NEAR(odom->pose.pose.position.y, origin == "start" ? 0.0 : 1.5, 1e-3);
  }
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "node_params_test", 0, bayes_imitation::testing::RemoveTempFiles);
}
