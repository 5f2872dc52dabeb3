#include "bayes_imitation/ros/msg_conversion.h"

#include <cmath>
#include <vector>

#include "bayes_imitation/core/features/scan_resampling.h"

namespace bayes_imitation {
namespace {

constexpr double kMmPerM = 1000.0;
constexpr double kDegPerRad = 180.0 / M_PI;

// LaserScan ranges are float32 metres, which cannot hold most mm values
// exactly (0.45f is 0.44999999 m). Rounding to the micrometre removes that
// representation error (below 0.25 um up to 4 m) so that the Distance rule's
// halves (450 mm -> D = 5) behave as on the sensor's integer millimetres.
double RangeMmFromFloatMetres(float range_m) {
  if (!std::isfinite(range_m)) return range_m;
  return std::round(static_cast<double>(range_m) * 1e6) / 1e3;
}

}  // namespace

Scan ScanFromLaserScan(const sensor_msgs::LaserScan& msg) {
  std::vector<double> ranges_mm;
  ranges_mm.reserve(msg.ranges.size());
  for (const float range_m : msg.ranges) ranges_mm.push_back(RangeMmFromFloatMetres(range_m));
  LaserGeometry geometry;
  geometry.angle_min_deg = kDegPerRad * msg.angle_min;
  geometry.angle_increment_deg = kDegPerRad * msg.angle_increment;
  return ResampleToPaperBeams(ranges_mm, geometry, msg.header.stamp.toSec());
}

void TwistToMmDeg(const geometry_msgs::Twist& twist, double* trans_mm_s, double* rot_deg_s) {
  *trans_mm_s = kMmPerM * twist.linear.x;
  *rot_deg_s = kDegPerRad * twist.angular.z;
}

geometry_msgs::Twist TwistFromMmDeg(double trans_mm_s, double rot_deg_s) {
  geometry_msgs::Twist twist;
  twist.linear.x = trans_mm_s / kMmPerM;
  twist.angular.z = rot_deg_s / kDegPerRad;
  return twist;
}

nav_msgs::Odometry OdometryFromPose(const Pose2D& pose, double trans_mm_s, double rot_deg_s,
                                    const ros::Time& stamp, const std::string& odom_frame,
                                    const std::string& base_frame) {
  nav_msgs::Odometry msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = odom_frame;
  msg.child_frame_id = base_frame;
  msg.pose.pose.position.x = pose.x_mm / kMmPerM;
  msg.pose.pose.position.y = pose.y_mm / kMmPerM;
  const double yaw = pose.theta_deg / kDegPerRad;
  msg.pose.pose.orientation.z = std::sin(yaw / 2);
  msg.pose.pose.orientation.w = std::cos(yaw / 2);
  msg.twist.twist = TwistFromMmDeg(trans_mm_s, rot_deg_s);
  return msg;
}

geometry_msgs::TransformStamped TransformFromOdometry(const nav_msgs::Odometry& odom) {
  geometry_msgs::TransformStamped t;
  t.header = odom.header;
  t.child_frame_id = odom.child_frame_id;
  t.transform.translation.x = odom.pose.pose.position.x;
  t.transform.translation.y = odom.pose.pose.position.y;
  t.transform.translation.z = odom.pose.pose.position.z;
  t.transform.rotation = odom.pose.pose.orientation;
  return t;
}

}  // namespace bayes_imitation
