// p3dx_base_node's conversions, against hand-computed messages.

#include <gtest/gtest.h>
#include <tf2/utils.h>

#include <cmath>

#include "bayes_imitation/ros/msg_conversion.h"
#include "p3dx_base_node.h"

namespace bayes_imitation {
namespace {

TEST(P3dxBaseConversions, OdometryInRep103Units) {
  // 1234 mm, -500 mm, 90 deg; 250 mm/s, -30 deg/s.
  const nav_msgs::Odometry o =
      OdometryFromPose(Pose2D{1234, -500, 90}, {250, -30}, ros::Time(5, 0), "odom", "base_link");
  EXPECT_EQ(o.header.frame_id, "odom");
  EXPECT_EQ(o.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(o.pose.pose.position.x, 1.234);
  EXPECT_DOUBLE_EQ(o.pose.pose.position.y, -0.5);
  // yaw 90 deg: quaternion (0, 0, sin 45, cos 45).
  EXPECT_NEAR(o.pose.pose.orientation.z, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(o.pose.pose.orientation.w, std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(o.twist.twist.linear.x, 0.25);
  EXPECT_NEAR(o.twist.twist.angular.z, -30 * M_PI / 180, 1e-12);
  const geometry_msgs::TransformStamped t =
      TransformFromPose(Pose2D{1234, -500, 90}, ros::Time(5, 0), "odom", "base_link");
  EXPECT_EQ(t.header.frame_id, "odom");
  EXPECT_EQ(t.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(t.transform.translation.x, 1.234);
  EXPECT_NEAR(tf2::getYaw(t.transform.rotation), M_PI / 2, 1e-12);
}

TEST(P3dxBaseConversions, SonarPointsAtTheirTransducers) {
  arcos::ArcosParams params;
  params.sonars = {{69, 136, 90}, {166, -27, -10}};
  arcos::ArcosStatus s;
  s.sonar_mm = {{0, 1000.0}, {1, 500.0}, {7, 300.0}};  // 7: no such transducer, skipped
  const sensor_msgs::PointCloud cloud = SonarCloudFromStatus(s, params, "base_link", ros::Time(1, 0));
  ASSERT_EQ(cloud.points.size(), 2u);
  // Transducer 0 at (69, 136) facing 90 deg, 1000 mm: (69, 1136) mm.
  EXPECT_NEAR(cloud.points[0].x, 0.069, 1e-6);
  EXPECT_NEAR(cloud.points[0].y, 1.136, 1e-6);
  // Transducer 1 at (166, -27) facing -10 deg, 500 mm:
  // (166 + 500 cos 10, -27 - 500 sin 10) = (658.4039, -113.8241) mm.
  EXPECT_NEAR(cloud.points[1].x, 0.6584039, 1e-6);
  EXPECT_NEAR(cloud.points[1].y, -0.1138241, 1e-6);
}

TEST(P3dxBaseConversions, BumperBits) {
  arcos::ArcosStatus s;
  s.front_bumpers = 0x05;  // bumpers 0 and 2
  s.rear_bumpers = 0x10;   // bumper 4
  const BumperState b = BumperStateFromStatus(s, 5, 5, ros::Time(1, 0));
  ASSERT_EQ(b.front_bumpers.size(), 5u);
  EXPECT_TRUE(b.front_bumpers[0]);
  EXPECT_FALSE(b.front_bumpers[1]);
  EXPECT_TRUE(b.front_bumpers[2]);
  EXPECT_TRUE(b.rear_bumpers[4]);
  EXPECT_FALSE(b.rear_bumpers[0]);
}

TEST(P3dxBaseConversions, DiagnosticsLevels) {
  arcos::ArcosStatus previous, now;
  now.state = arcos::ArcosDriverState::kConnected;
  now.motors_enabled = true;
  EXPECT_EQ(ToDiagnosticStatus(now, previous).level, diagnostic_msgs::DiagnosticStatus::OK);
  now.bad_checksum = 2;
  auto d = ToDiagnosticStatus(now, previous);
  EXPECT_EQ(d.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_NE(d.message.find("2 packet(s) dropped"), std::string::npos);
  previous = now;
  now.motors_enabled = false;
  EXPECT_EQ(ToDiagnosticStatus(now, previous).level, diagnostic_msgs::DiagnosticStatus::WARN);
  now.state = arcos::ArcosDriverState::kWaitingToReconnect;
  now.last_error = "/dev/ttyUSB0: device gone";
  d = ToDiagnosticStatus(now, previous);
  EXPECT_EQ(d.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  EXPECT_NE(d.message.find("device gone"), std::string::npos);
}

}  // namespace
}  // namespace bayes_imitation
