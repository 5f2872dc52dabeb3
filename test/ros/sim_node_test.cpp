// Drives the real sim_node in the box world (4000 x 3000 mm, robot at
// (2000, 1500) facing east, laser 100 mm ahead of base_link per the URDF)
// and checks what it publishes against hand-computed values.
#include <cmath>
#include <functional>
#include <optional>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "rostest_main.h"

namespace {

constexpr double kDeg = M_PI / 180.0;

class SimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scan_sub_ = nh_.subscribe<sensor_msgs::LaserScan>("scan", 10, [this](const sensor_msgs::LaserScan::ConstPtr& m) { scan_ = *m; });
    odom_sub_ = nh_.subscribe<nav_msgs::Odometry>("odom", 10, [this](const nav_msgs::Odometry::ConstPtr& m) { odom_ = *m; });
    truth_sub_ = nh_.subscribe<nav_msgs::Odometry>("ground_truth", 10, [this](const nav_msgs::Odometry::ConstPtr& m) { truth_ = *m; });
    bump_sub_ = nh_.subscribe<geometry_msgs::PointStamped>("bump", 10, [this](const geometry_msgs::PointStamped::ConstPtr& m) { bump_ = *m; });
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    ASSERT_TRUE(SpinUntil([this] { return scan_ && odom_ && truth_ && cmd_pub_.getNumSubscribers() > 0; }, 30.0))
        << "sim_node did not come up";
  }

  // Spins (wall clock) until `done` or the timeout; true if done.
  bool SpinUntil(const std::function<bool()>& done, double timeout_s) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < deadline) {
      ros::spinOnce();
      if (done()) return true;
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  // Publishes a twist every 0.1 s of sim time for `sim_seconds`.
  void Drive(double v_m_s, double w_rad_s, double sim_seconds) {
    geometry_msgs::Twist twist;
    twist.linear.x = v_m_s;
    twist.angular.z = w_rad_s;
    const ros::Time end = ros::Time::now() + ros::Duration(sim_seconds);
    while (ros::Time::now() < end && ros::ok()) {
      cmd_pub_.publish(twist);
      ros::spinOnce();
      ros::WallDuration(0.02).sleep();
    }
  }

  ros::NodeHandle nh_;
  ros::Subscriber scan_sub_, odom_sub_, truth_sub_, bump_sub_;
  ros::Publisher cmd_pub_;
  std::optional<sensor_msgs::LaserScan> scan_;
  std::optional<nav_msgs::Odometry> odom_, truth_;
  std::optional<geometry_msgs::PointStamped> bump_;
};

TEST_F(SimNodeTest, ScanHasTheUrgGeometryAndHandComputedRanges) {
  const sensor_msgs::LaserScan& s = *scan_;
  EXPECT_EQ(s.header.frame_id, "laser");
  ASSERT_EQ(s.ranges.size(), 161u);
  EXPECT_NEAR(s.angle_min, -80 * kDeg, 1e-6);
  EXPECT_NEAR(s.angle_max, 80 * kDeg, 1e-6);
  EXPECT_NEAR(s.angle_increment, 1 * kDeg, 1e-6);
  EXPECT_NEAR(s.range_min, 0.02, 1e-6);
  EXPECT_NEAR(s.range_max, 3.995, 1e-6);
  EXPECT_NEAR(s.scan_time, 0.1, 1e-6);
  // At the start: laser at (2100, 1500); east wall 1900 mm ahead; the
  // leftmost beam (80 deg) meets the north wall at 1500 / sin(80) = 1523 mm.
  EXPECT_NEAR(s.ranges[80], 1.900, 0.0015);
  EXPECT_NEAR(s.ranges[160], 1.523, 0.0015);
  EXPECT_NEAR(s.ranges[0], 1.523, 0.0015);
}

TEST_F(SimNodeTest, PublishesClockInSimTime) {
  ASSERT_TRUE(ros::Time::isSimTime());
  const ros::Time t0 = ros::Time::now();
  ASSERT_TRUE(SpinUntil([&] { return ros::Time::now() > t0 + ros::Duration(0.5); }, 5.0));
}

TEST_F(SimNodeTest, CmdVelDrivesOdomAndTfAndResetLiftsTheRobot) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  const double x0 = odom_->pose.pose.position.x;
  EXPECT_NEAR(x0, 2.0, 1e-3);  // odometry starts at the start pose
  Drive(0.3, 0.0, 2.0);
  // Still under the last command: 0.3 m/s straight east.
  EXPECT_NEAR(odom_->twist.twist.linear.x, 0.3, 0.01);
  const double travelled = odom_->pose.pose.position.x - x0;
  // >= 1 s of ramp (0.15 m) plus some cruising; < 2 s at full speed.
  EXPECT_GT(travelled, 0.2);
  EXPECT_LT(travelled, 0.6);
  EXPECT_NEAR(odom_->pose.pose.position.y, 1.5, 1e-3);
  // The watchdog stops the robot 0.6 s after the last cmd_vel.
  ASSERT_TRUE(SpinUntil([this] { return std::abs(odom_->twist.twist.linear.x) < 1e-6; }, 5.0));

  ASSERT_TRUE(SpinUntil([&] { return buffer.canTransform("odom", "base_link", ros::Time(0)); }, 5.0));
  const auto odom_base = buffer.lookupTransform("odom", "base_link", ros::Time(0));
  EXPECT_NEAR(odom_base.transform.translation.x, odom_->pose.pose.position.x, 1e-3);
  EXPECT_NEAR(odom_base.transform.translation.y, 1.5, 1e-3);
  // base_link -> laser from the URDF via robot_state_publisher.
  ASSERT_TRUE(SpinUntil([&] { return buffer.canTransform("base_link", "laser", ros::Time(0)); }, 5.0));
  const auto base_laser = buffer.lookupTransform("base_link", "laser", ros::Time(0));
  EXPECT_NEAR(base_laser.transform.translation.x, 0.100, 1e-6);
  EXPECT_NEAR(base_laser.transform.translation.z, 0.250, 1e-6);

  // Lift and replace: ground truth jumps back to q0; odometry does not.
  const double odom_before = odom_->pose.pose.position.x;
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::waitForService("/sim_node/reset", ros::Duration(5.0)));
  ASSERT_TRUE(ros::service::call("/sim_node/reset", reset));
  EXPECT_TRUE(reset.response.success) << reset.response.message;
  ASSERT_TRUE(SpinUntil([this] { return std::abs(truth_->pose.pose.position.x - 2.0) < 1e-3; }, 5.0));
  EXPECT_NEAR(odom_->pose.pose.position.x, odom_before, 1e-3);
  // map -> base_link follows the ground truth.
  ASSERT_TRUE(SpinUntil([&] {
    return buffer.canTransform("map", "base_link", ros::Time(0)) &&
           std::abs(buffer.lookupTransform("map", "base_link", ros::Time(0)).transform.translation.x - 2.0) < 1e-3;
  }, 5.0));
}

TEST_F(SimNodeTest, DrivingIntoTheWallPublishesABump) {
  // The east wall is 1850 mm ahead of the front: ~3.5 s at up to 1 m/s.
  Drive(1.0, 0.0, 5.0);
  ASSERT_TRUE(SpinUntil([this] { return bump_.has_value(); }, 5.0)) << "no bump";
  EXPECT_EQ(bump_->header.frame_id, "map");
  EXPECT_NEAR(bump_->point.x, 4.0, 0.02);
  EXPECT_NEAR(bump_->point.y, 1.5, 0.16);
  // The robot is held by the wall, not through it.
  EXPECT_LT(truth_->pose.pose.position.x + 0.150, 4.0 + 0.006);
}

TEST_F(SimNodeTest, ResetToAStartRegionDrawsAPoseInside) {
  // worlds/box.yaml: region "anywhere" is x 500..3500, y 500..2500 mm.
  ros::param::set("/sim_node/reset_to", std::string("anywhere"));
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("/sim_node/reset", reset));
  EXPECT_TRUE(reset.response.success) << reset.response.message;
  ros::WallDuration(0.3).sleep();
  truth_.reset();
  ASSERT_TRUE(SpinUntil([this] { return truth_.has_value(); }, 5.0));
  EXPECT_GE(truth_->pose.pose.position.x, 0.5);
  EXPECT_LE(truth_->pose.pose.position.x, 3.5);
  EXPECT_GE(truth_->pose.pose.position.y, 0.5);
  EXPECT_LE(truth_->pose.pose.position.y, 2.5);
  ros::param::set("/sim_node/reset_to", std::string("no_such_pose"));
  ASSERT_TRUE(ros::service::call("/sim_node/reset", reset));
  EXPECT_FALSE(reset.response.success);
  EXPECT_NE(reset.response.message.find("no start pose 'no_such_pose'"), std::string::npos) << reset.response.message;
}

}  // namespace

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "sim_node_test", 0);
}
