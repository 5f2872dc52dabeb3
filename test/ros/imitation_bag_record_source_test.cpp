// Learning records from a bag written here: each scan is paired with the
// latest velocity before it (odometry, Twist or TwistStamped); scans before
// any velocity are dropped and counted; bad bags and topics are named.
#include "src/tools/bag_record_source.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>

namespace bayes_imitation {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

std::string TempBag(const std::string& name) {
  return "/tmp/bayes_imitation_bag_test_" + std::to_string(getpid()) + "_" + name + ".bag";
}

sensor_msgs::LaserScan Scan(double t, float range_ahead_m) {
  sensor_msgs::LaserScan scan;
  scan.header.stamp = ros::Time(t);
  scan.header.frame_id = "laser";
  scan.angle_min = static_cast<float>(-80.0 * kRadPerDeg);
  scan.angle_increment = static_cast<float>(kRadPerDeg);
  scan.angle_max = static_cast<float>(80.0 * kRadPerDeg);
  scan.ranges.assign(161, 3.995f);
  scan.ranges[80] = range_ahead_m;
  return scan;
}

nav_msgs::Odometry Odom(double t, double v, double w, double x) {
  nav_msgs::Odometry odom;
  odom.header.stamp = ros::Time(t);
  odom.pose.pose.position.x = x;
  odom.pose.pose.orientation.w = 1.0;
  odom.twist.twist.linear.x = v;
  odom.twist.twist.angular.z = w;
  return odom;
}

class BagRecordSourceTest : public ::testing::Test {
 protected:
  void SetUp() override { ros::Time::init(); }
  void TearDown() override {
    for (const std::string& p : paths_) std::remove(p.c_str());
  }
  std::string NewBag(const std::string& name) {
    paths_.push_back(TempBag(name));
    return paths_.back();
  }
  std::vector<std::string> paths_;
};

TEST_F(BagRecordSourceTest, PairsEachScanWithTheLatestOdometryBeforeIt) {
  const std::string path = NewBag("odom");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.write("/scan", ros::Time(10.0), Scan(10.0, 1.0f));  // before any odometry: dropped
    bag.write("/odom", ros::Time(10.1), Odom(10.1, 0.2, 0.1, 1.0));
    bag.write("/scan", ros::Time(10.2), Scan(10.2, 0.25f));
    bag.write("/scan", ros::Time(10.3), Scan(10.3, 0.5f));
    bag.write("/odom", ros::Time(10.35), Odom(10.35, -0.1, 0.0, 2.0));
    bag.write("/odom_other", ros::Time(10.36), Odom(10.36, 9.0, 9.0, 9.0));  // other topic
    bag.write("/scan", ros::Time(10.4), Scan(10.4, 0.7f));
  }
  BagRecordSourceOptions options;
  options.path = path;  // topics default to scan and odom, without the slash
  BagRecordSource source(options);
  EXPECT_EQ(source.Description(), path);
  EXPECT_GT(source.Bytes(), 0u);

  ScanLogRecord r;
  ASSERT_TRUE(source.Next(&r));
  EXPECT_EQ(r.scan_id, 1);
  EXPECT_NEAR(r.time_s, 0.0, 1e-9);
  EXPECT_NEAR(r.trans_mm_s, 200.0, 1e-9);
  EXPECT_NEAR(r.rot_deg_s, 0.1 / kRadPerDeg, 1e-9);
  EXPECT_NEAR(r.robot_global.x_mm, 1000.0, 1e-9);
  EXPECT_NEAR(r.scan.ranges_mm[80], 250.0, 1e-3);
  ASSERT_TRUE(source.Next(&r));
  EXPECT_EQ(r.scan_id, 2);
  EXPECT_NEAR(r.time_s, 0.1, 1e-6);
  EXPECT_NEAR(r.trans_mm_s, 200.0, 1e-9) << "still the odometry of 10.1 s";
  EXPECT_NEAR(r.scan.ranges_mm[80], 500.0, 1e-3);
  ASSERT_TRUE(source.Next(&r));
  EXPECT_NEAR(r.trans_mm_s, -100.0, 1e-9);
  EXPECT_NEAR(r.rot_deg_s, 0.0, 1e-9);
  EXPECT_NEAR(r.robot_global.x_mm, 2000.0, 1e-9);
  EXPECT_NEAR(r.scan.ranges_mm[80], 700.0, 1e-3);
  EXPECT_FALSE(source.Next(&r));
  EXPECT_FALSE(source.Next(&r));

  EXPECT_EQ(source.records_read(), 3);
  EXPECT_EQ(source.bad_records_skipped(), 1);
  ASSERT_EQ(source.bad_record_messages().size(), 1u);
  EXPECT_NE(source.bad_record_messages()[0].find("no message on /odom"), std::string::npos);
}

TEST_F(BagRecordSourceTest, TwistAndTwistStampedVelocityTopics) {
  const std::string path = NewBag("twist");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    geometry_msgs::Twist twist;
    twist.linear.x = 0.3;
    twist.angular.z = -0.2;
    bag.write("/cmd_vel", ros::Time(1.0), twist);
    bag.write("/base_scan", ros::Time(1.1), Scan(1.1, 1.0f));
    geometry_msgs::TwistStamped stamped;
    stamped.twist.linear.x = 0.05;
    bag.write("/cmd_vel_stamped", ros::Time(1.0), stamped);
  }
  BagRecordSourceOptions options;
  options.path = path;
  options.scan_topic = "/base_scan";
  options.velocity_topic = "cmd_vel";
  BagRecordSource source(options);
  ScanLogRecord r;
  ASSERT_TRUE(source.Next(&r));
  EXPECT_NEAR(r.trans_mm_s, 300.0, 1e-9);
  EXPECT_NEAR(r.rot_deg_s, -0.2 / kRadPerDeg, 1e-9);
  EXPECT_FALSE(source.Next(&r));

  options.velocity_topic = "cmd_vel_stamped";
  BagRecordSource stamped_source(options);
  ASSERT_TRUE(stamped_source.Next(&r));
  EXPECT_NEAR(r.trans_mm_s, 50.0, 1e-9);
}

TEST_F(BagRecordSourceTest, ErrorsNameTheFileAndTopic) {
  BagRecordSourceOptions options;
  options.path = TempBag("missing");
  try {
    BagRecordSource source(options);
    FAIL() << "a missing bag must throw";
  } catch (const BagRecordSourceError& e) {
    EXPECT_NE(std::string(e.what()).find(options.path), std::string::npos) << e.what();
  }

  options.path = NewBag("garbage");
  std::ofstream(options.path) << "not a bag\n";
  EXPECT_THROW(BagRecordSource source(options), BagRecordSourceError);

  options.path = NewBag("topics");
  {
    rosbag::Bag bag(options.path, rosbag::bagmode::Write);
    bag.write("/scan", ros::Time(1.0), Scan(1.0, 1.0f));
    bag.write("/odom", ros::Time(1.0), Scan(1.0, 1.0f));  // wrong type on the velocity topic
  }
  options.scan_topic = "no_such_topic";
  try {
    BagRecordSource source(options);
    FAIL() << "a topic without messages must throw";
  } catch (const BagRecordSourceError& e) {
    EXPECT_NE(std::string(e.what()).find("/no_such_topic"), std::string::npos) << e.what();
  }
  options.scan_topic = "scan";
  try {
    BagRecordSource source(options);
    FAIL() << "a LaserScan on the velocity topic must throw";
  } catch (const BagRecordSourceError& e) {
    EXPECT_NE(std::string(e.what()).find("/odom: sensor_msgs/LaserScan"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bayes_imitation
