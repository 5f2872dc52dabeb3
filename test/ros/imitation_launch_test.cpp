// learn.launch end to end: the operator's commands on teleop/cmd_vel reach
// the simulated base through imitation_node, the robot moves (odom), and the
// log records the scans with the measured velocities.
#include <atomic>
#include <cstdio>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/io/scan_log.h"
#include "test/ros/imitation_test_util.h"
#include "rostest_main.h"

namespace bayes_imitation {
namespace {

using testing::WaitFor;

TEST(ImitationLaunchTest, TeleopDrivesTheSimulatedRobotAndIsRecorded) {
  ros::NodeHandle nh;
  std::string log_path;
  ASSERT_TRUE(ros::NodeHandle("~").getParam("log", log_path));
  std::atomic<double> odom_speed{0.0}, max_odom_speed{0.0};
  std::atomic<int> marker_arrays{0};
  ros::Publisher teleop = nh.advertise<geometry_msgs::Twist>("teleop/cmd_vel", 10);
  ros::Subscriber odom = nh.subscribe<nav_msgs::Odometry>(
      "odom", 10, [&](const nav_msgs::Odometry::ConstPtr& msg) {
        odom_speed = msg->twist.twist.linear.x;
        if (odom_speed > max_odom_speed) max_odom_speed = odom_speed.load();
      });
  ros::Subscriber markers = nh.subscribe<visualization_msgs::MarkerArray>(
      "imitation/markers", 10,
      [&](const visualization_msgs::MarkerArray::ConstPtr&) { ++marker_arrays; });
  ASSERT_TRUE(WaitFor([&] { return teleop.getNumSubscribers() > 0 && odom.getNumPublishers() > 0; },
                      30.0))
      << "imitation_node or sim_node did not come up";
  ASSERT_TRUE(WaitFor([&] { return marker_arrays > 0; }, 20.0)) << "no scan handled";

  // 0.3 m/s for 3 s, repeated faster than the base's 0.6 s cmd_vel watchdog.
  geometry_msgs::Twist forward;
  forward.linear.x = 0.3;
  for (int i = 0; i < 30; ++i) {
    teleop.publish(forward);
    ros::WallDuration(0.1).sleep();
  }
  teleop.publish(geometry_msgs::Twist());
  // MobileSim's 0.3 m/s^2 reaches 0.3 m/s after 1 s.
  EXPECT_NEAR(max_odom_speed.load(), 0.3, 0.02);
  ASSERT_TRUE(WaitFor([&] { return std::abs(odom_speed.load()) < 1e-3; }, 5.0)) << "did not stop";
  ros::WallDuration(0.3).sleep();

  ScanLogReader reader(log_path);
  ScanLogRecord record;
  int records = 0, moving = 0;
  while (reader.Next(&record)) {
    ++records;
    if (std::abs(record.trans_mm_s - 300.0) < 20.0) ++moving;
  }
  // 10 scans/s over at least 3 s, and the cruise at 300 mm/s (about 2 s) recorded.
  EXPECT_GE(records, 30);
  EXPECT_GE(moving, 10);
  std::remove(log_path.c_str());
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "imitation_launch_test");
}
