// Publishes LaserScans with the spec's worked examples and checks the cell
// that the real cell_node publishes (expected cells from docs/models.md, "paper").
#include <atomic>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Int32.h>

#include "rostest_main.h"

namespace {

// A URG-like scan in ROS units: 161 beams, -80..80 deg, everything 3.995 m.
sensor_msgs::LaserScan FarScan() {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "laser";
  scan.header.stamp = ros::Time::now();
  scan.angle_min = -80.0 * M_PI / 180.0;
  scan.angle_increment = M_PI / 180.0;
  scan.angle_max = 80.0 * M_PI / 180.0;
  scan.range_min = 0.02f;
  scan.range_max = 3.995f;
  scan.ranges.assign(161, 3.995f);
  return scan;
}

class CellNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scan_pub_ = node_.advertise<sensor_msgs::LaserScan>("scan", 10);
    cell_sub_ = node_.subscribe<std_msgs::Int32>(
        "cell", 10, [this](const std_msgs::Int32::ConstPtr& msg) { last_cell_ = msg->data; });
    // Wait until cell_node is connected both ways.
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    while ((scan_pub_.getNumSubscribers() == 0 || cell_sub_.getNumPublishers() == 0) &&
           ros::WallTime::now() < deadline) {
      ros::WallDuration(0.05).sleep();
    }
    ASSERT_GT(scan_pub_.getNumSubscribers(), 0u) << "cell_node never subscribed to scan";
  }

  // Publishes `scan` until a cell arrives and returns it (-2 on timeout).
  int CellOf(const sensor_msgs::LaserScan& scan) {
    last_cell_ = -2;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while (last_cell_ == -2 && ros::WallTime::now() < deadline) {
      scan_pub_.publish(scan);
      ros::WallDuration(0.05).sleep();
    }
    return last_cell_;
  }

  ros::NodeHandle node_;
  ros::Publisher scan_pub_;
  ros::Subscriber cell_sub_;
  std::atomic<int> last_cell_{-2};  // written by the spinner thread
};

TEST_F(CellNodeTest, NothingNearIsCell150) { EXPECT_EQ(CellOf(FarScan()), 150); }

TEST_F(CellNodeTest, ObstacleAheadAt25cmIsCell75) {
  sensor_msgs::LaserScan scan = FarScan();
  scan.ranges[80] = 0.25f;  // D = 3, cones (3, 0) -> A = 15 -> 30 * 2 + 15
  EXPECT_EQ(CellOf(scan), 75);
}

TEST_F(CellNodeTest, LeftAndRightObstaclesAreCell145) {
  sensor_msgs::LaserScan scan = FarScan();
  scan.ranges[0] = 0.7f;
  scan.ranges[160] = 0.45f;  // D = 5 (450 mm), cones (5, 0) -> A = 25 -> 120 + 25
  EXPECT_EQ(CellOf(scan), 145);
}

TEST_F(CellNodeTest, MostlyInvalidScanHasNoCell) {
  sensor_msgs::LaserScan scan = FarScan();
  for (int i = 0; i < 81; ++i) scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(CellOf(scan), -1);  // 80 of 161 valid: fewer than half
}

}  // namespace

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "cell_node_test");
}
