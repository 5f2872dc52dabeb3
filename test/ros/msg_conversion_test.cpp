// ros/msg_conversion: every ROS <-> core conversion. Expected values by hand
// from REP-103 units (m, rad <-> mm, deg) and REP-117's range rules.
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/ros/msg_conversion.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {
namespace {

// 161 beams, -80..80 deg, as the URG and the paper: beam i is paper beam i.
sensor_msgs::LaserScan PaperGeometryScan(float range_min, float range_max, float fill_m) {
  sensor_msgs::LaserScan msg;
  msg.angle_min = static_cast<float>(-80.0 * M_PI / 180.0);
  msg.angle_increment = static_cast<float>(M_PI / 180.0);
  msg.angle_max = static_cast<float>(80.0 * M_PI / 180.0);
  msg.range_min = range_min;
  msg.range_max = range_max;
  msg.ranges.assign(161, fill_m);
  return msg;
}

TEST(MsgConversionTest, ReadingsBeyondRangeMaxHadNoEchoAndBelowRangeMinAreInvalid) {
  sensor_msgs::LaserScan msg = PaperGeometryScan(0.1f, 2.0f, 1.5f);
  msg.ranges[10] = 3.0f;    // beyond range_max 2 m
  msg.ranges[20] = 0.05f;   // below range_min 0.1 m
  msg.ranges[30] = 2.0f;    // exactly range_max: a reading
  msg.ranges[40] = 0.1f;    // exactly range_min: a reading
  msg.ranges[50] = std::numeric_limits<float>::infinity();
  msg.ranges[60] = std::numeric_limits<float>::quiet_NaN();
  const Scan scan = ScanFromLaserScan(msg);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[0], 1500.0);
  EXPECT_TRUE(std::isinf(scan.ranges_mm[10]) && scan.ranges_mm[10] > 0);
  EXPECT_TRUE(std::isnan(scan.ranges_mm[20]));
  EXPECT_DOUBLE_EQ(scan.ranges_mm[30], 2000.0);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[40], 100.0);
  EXPECT_TRUE(std::isinf(scan.ranges_mm[50]) && scan.ranges_mm[50] > 0);
  EXPECT_TRUE(std::isnan(scan.ranges_mm[60]));
}

TEST(MsgConversionTest, UnsetRangeLimitsAreIgnored) {
  sensor_msgs::LaserScan msg = PaperGeometryScan(0.0f, 0.0f, 3.0f);
  msg.ranges[5] = 0.01f;
  const Scan scan = ScanFromLaserScan(msg);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[0], 3000.0);
  EXPECT_DOUBLE_EQ(scan.ranges_mm[5], 10.0);  // the feature model's 20 mm rule judges it
}

TEST(MsgConversionTest, ASensorWithAShortRangeMaxSeesNothingBeyondIt) {
  // The spec's example r[80] = 250 mm, all else 3995: cell 75 (D 3, cones 3 and 0).
  // A laser whose range_max is 0.2 m did not see that obstacle: the scan is
  // all far, as with no obstacle at all.
  const std::shared_ptr<const FeatureModelInterface> paper = CreateFeatureModel("paper");
  sensor_msgs::LaserScan msg = PaperGeometryScan(0.02f, 3.995f, 3.995f);
  msg.ranges[80] = 0.25f;
  EXPECT_EQ(paper->Cell(ScanFromLaserScan(msg)), 75);
  const std::optional<int> far = paper->Cell(ScanFromLaserScan(PaperGeometryScan(0.02f, 3.995f, 3.995f)));
  msg.range_max = 0.2f;
  EXPECT_EQ(paper->Cell(ScanFromLaserScan(msg)), far);
}

TEST(MsgConversionTest, TwistOdometryAndYawInReps103Units) {
  const geometry_msgs::Twist twist = TwistFromVelocities({250.0, 90.0});
  EXPECT_DOUBLE_EQ(twist.linear.x, 0.25);
  EXPECT_NEAR(twist.angular.z, M_PI / 2, 1e-12);
  const Velocities back = VelocitiesFromTwist(twist);
  EXPECT_NEAR(back.trans_mm_s, 250.0, 1e-9);
  EXPECT_NEAR(back.rot_deg_s, 90.0, 1e-9);
  const nav_msgs::Odometry odom = OdometryFromPose({1500.0, -200.0, 90.0}, {100.0, -30.0}, ros::Time(2.0), "odom",
                                                   "base_link");
  EXPECT_DOUBLE_EQ(odom.pose.pose.position.x, 1.5);
  EXPECT_DOUBLE_EQ(odom.pose.pose.position.y, -0.2);
  EXPECT_NEAR(odom.pose.pose.orientation.z, std::sqrt(0.5), 1e-12);  // sin(45 deg)
  EXPECT_NEAR(odom.pose.pose.orientation.w, std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(odom.twist.twist.linear.x, 0.1);
  EXPECT_EQ(odom.header.frame_id, "odom");
  EXPECT_EQ(odom.child_frame_id, "base_link");
  const Pose2D pose = PoseFromOdometry(odom);
  EXPECT_NEAR(pose.x_mm, 1500.0, 1e-9);
  EXPECT_NEAR(pose.y_mm, -200.0, 1e-9);
  EXPECT_NEAR(pose.theta_deg, 90.0, 1e-9);
}

// The marker builders' scalars: 1 m = 1000 mm, 180 deg = pi rad.
TEST(MsgConversionTest, MetresAndRadiansOfTheMarkers) {
  EXPECT_DOUBLE_EQ(MetresFromMm(1234.0), 1.234);
  EXPECT_DOUBLE_EQ(MetresFromMm(-40.0), -0.04);
  EXPECT_DOUBLE_EQ(RadiansFromDeg(180.0), M_PI);
  EXPECT_DOUBLE_EQ(RadiansFromDeg(-90.0), -M_PI / 2);
  EXPECT_DOUBLE_EQ(RadiansFromDeg(0.5), M_PI / 360.0);
  const geometry_msgs::Point p = PointFromMm(2500.0, -750.0);
  EXPECT_DOUBLE_EQ(p.x, 2.5);
  EXPECT_DOUBLE_EQ(p.y, -0.75);
}

}  // namespace
}  // namespace bayes_imitation
