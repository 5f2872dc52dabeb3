#include "bayes_imitation/ros/msg_conversion.h"

#include <cmath>
#include <limits>
#include <vector>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include "bayes_imitation/core/features/scan_resampling.h"

namespace bayes_imitation {
namespace {

constexpr double kMmPerM = 1000.0;
constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double kRadPerDeg = M_PI / 180.0;

// LaserScan ranges are float32 metres, which cannot hold most mm values
// exactly (0.45f is 0.44999999 m). Rounding to the micrometre removes that
// representation error (below 0.25 um up to 4 m) so that the Distance rule's
// halves (450 mm -> D = 5) behave as on the sensor's integer millimetres.
double RangeMmFromFloatMetres(float range_m) {
  if (!std::isfinite(range_m)) return range_m;
  return std::round(static_cast<double>(range_m) * 1e6) / 1e3;
}

bool IsSetLimit(float limit_m) { return std::isfinite(limit_m) && limit_m > 0.0f; }

}  // namespace

Scan ScanFromLaserScan(const sensor_msgs::LaserScan& msg) {
  const bool has_min = IsSetLimit(msg.range_min);
  const bool has_max = IsSetLimit(msg.range_max) && (!has_min || msg.range_max > msg.range_min);
  std::vector<double> ranges_mm;
  ranges_mm.reserve(msg.ranges.size());
  for (const float range_m : msg.ranges) {
    double mm = RangeMmFromFloatMetres(range_m);
    if (std::isfinite(range_m)) {
      // Compared in float metres, as the message states both.
      if (has_min && range_m < msg.range_min) mm = std::numeric_limits<double>::quiet_NaN();
      else if (has_max && range_m > msg.range_max) mm = std::numeric_limits<double>::infinity();
    }
    ranges_mm.push_back(mm);
  }
  LaserGeometry geometry;
  geometry.angle_min_deg = kDegPerRad * msg.angle_min;
  geometry.angle_increment_deg = kDegPerRad * msg.angle_increment;
  return ResampleToPaperBeams(ranges_mm, geometry, msg.header.stamp.toSec());
}

sensor_msgs::LaserScan LaserScanFromScan(const Scan& scan, const ros::Time& stamp,
                                         const std::string& frame_id, double min_range_mm,
                                         double max_range_mm, double rate_hz) {
  sensor_msgs::LaserScan msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame_id;
  msg.angle_min = kFirstBeamDeg * kRadPerDeg;
  msg.angle_max = BeamAngleDeg(kScanBeams - 1) * kRadPerDeg;
  msg.angle_increment = kBeamStepDeg * kRadPerDeg;
  msg.scan_time = 1.0 / rate_hz;
  msg.time_increment = 0.0;  // the simulated sweep is instantaneous
  msg.range_min = min_range_mm / kMmPerM;
  msg.range_max = max_range_mm / kMmPerM;
  msg.ranges.reserve(kScanBeams);
  for (double r : scan.ranges_mm) msg.ranges.push_back(static_cast<float>(r / kMmPerM));
  return msg;
}

Velocities VelocitiesFromTwist(const geometry_msgs::Twist& twist) {
  return {kMmPerM * twist.linear.x, kDegPerRad * twist.angular.z};
}

geometry_msgs::Twist TwistFromVelocities(const Velocities& velocities) {
  geometry_msgs::Twist twist;
  twist.linear.x = velocities.trans_mm_s / kMmPerM;
  twist.angular.z = velocities.rot_deg_s * kRadPerDeg;
  return twist;
}

void TwistToMmDeg(const geometry_msgs::Twist& twist, double* trans_mm_s, double* rot_deg_s) {
  const Velocities v = VelocitiesFromTwist(twist);
  *trans_mm_s = v.trans_mm_s;
  *rot_deg_s = v.rot_deg_s;
}

geometry_msgs::Twist TwistFromMmDeg(double trans_mm_s, double rot_deg_s) {
  return TwistFromVelocities({trans_mm_s, rot_deg_s});
}

geometry_msgs::Quaternion QuaternionFromYaw(double yaw_rad) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw_rad / 2.0);
  q.w = std::cos(yaw_rad / 2.0);
  return q;
}

double YawFromQuaternion(const geometry_msgs::Quaternion& q) {
  return tf2::getYaw(tf2::Quaternion(q.x, q.y, q.z, q.w));
}

Pose2D PoseFromPoseMsg(const geometry_msgs::Pose& pose) {
  return {kMmPerM * pose.position.x, kMmPerM * pose.position.y,
          kDegPerRad * YawFromQuaternion(pose.orientation)};
}

Pose2D PoseFromOdometry(const nav_msgs::Odometry& odom) { return PoseFromPoseMsg(odom.pose.pose); }

Pose2D PoseFromPose2DMsg(const geometry_msgs::Pose2D& pose) {
  return {kMmPerM * pose.x, kMmPerM * pose.y, kDegPerRad * pose.theta};
}

nav_msgs::Odometry OdometryFromPose(const Pose2D& pose, const Velocities& velocities,
                                    const ros::Time& stamp, const std::string& frame,
                                    const std::string& child_frame) {
  nav_msgs::Odometry msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.child_frame_id = child_frame;
  msg.pose.pose.position.x = pose.x_mm / kMmPerM;
  msg.pose.pose.position.y = pose.y_mm / kMmPerM;
  msg.pose.pose.orientation = QuaternionFromYaw(pose.theta_deg * kRadPerDeg);
  msg.twist.twist = TwistFromVelocities(velocities);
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

geometry_msgs::TransformStamped TransformFromPose(const Pose2D& pose, const ros::Time& stamp,
                                                 const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = pose.x_mm / kMmPerM;
  t.transform.translation.y = pose.y_mm / kMmPerM;
  t.transform.rotation = QuaternionFromYaw(pose.theta_deg * kRadPerDeg);
  return t;
}

geometry_msgs::Point PointFromMm(double x_mm, double y_mm) {
  geometry_msgs::Point p;
  p.x = MetresFromMm(x_mm);
  p.y = MetresFromMm(y_mm);
  return p;
}

double MetresFromMm(double mm) { return mm / kMmPerM; }

double RadiansFromDeg(double deg) { return deg * kRadPerDeg; }

sensor_msgs::LaserScan LaserScanFromFullScan(const urg::FullScan& scan, const std::string& frame_id) {
  sensor_msgs::LaserScan msg;
  msg.header.stamp = ros::Time(scan.stamp_s);
  msg.header.frame_id = frame_id;
  msg.angle_min = static_cast<float>(scan.angle_min_rad);
  msg.angle_max = static_cast<float>(scan.angle_max_rad);
  msg.angle_increment = static_cast<float>(scan.angle_increment_rad);
  msg.time_increment = static_cast<float>(scan.time_increment_s);
  msg.scan_time = static_cast<float>(scan.scan_time_s);
  msg.range_min = static_cast<float>(scan.range_min_m);
  msg.range_max = static_cast<float>(scan.range_max_m);
  msg.ranges.reserve(scan.ranges_mm.size());
  const double min_mm = scan.range_min_m * 1000.0;
  for (uint32_t mm : scan.ranges_mm) {
    msg.ranges.push_back(mm < min_mm ? std::numeric_limits<float>::quiet_NaN()
                                     : static_cast<float>(mm * 1e-3));
  }
  return msg;
}

sensor_msgs::PointCloud SonarCloudFromStatus(const arcos::ArcosStatus& status,
                                     const arcos::ArcosParams& params, const std::string& frame,
                                     const ros::Time& stamp) {
  sensor_msgs::PointCloud cloud;
  cloud.header.stamp = stamp;
  cloud.header.frame_id = frame;
  for (const auto& [number, range_mm] : status.sonar_mm) {
    if (number < 0 || number >= static_cast<int>(params.sonars.size())) continue;  // unknown transducer
    const arcos::SonarPose& s = params.sonars[static_cast<size_t>(number)];
    const double a = RadiansFromDeg(s.heading_deg);
    geometry_msgs::Point32 p;
    p.x = static_cast<float>(MetresFromMm(s.x_mm + range_mm * std::cos(a)));
    p.y = static_cast<float>(MetresFromMm(s.y_mm + range_mm * std::sin(a)));
    cloud.points.push_back(p);
  }
  return cloud;
}

BumperState BumperStateFromStatus(const arcos::ArcosStatus& status, int front, int rear,
                          const ros::Time& stamp) {
  BumperState msg;
  msg.header.stamp = stamp;
  for (int i = 0; i < front; ++i) msg.front_bumpers.push_back((status.front_bumpers >> i) & 1);
  for (int i = 0; i < rear; ++i) msg.rear_bumpers.push_back((status.rear_bumpers >> i) & 1);
  return msg;
}

diagnostic_msgs::KeyValue DiagnosticEntry(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}

}  // namespace bayes_imitation
