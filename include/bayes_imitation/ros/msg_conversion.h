#ifndef BAYES_IMITATION_ROS_MSG_CONVERSION_H_
#define BAYES_IMITATION_ROS_MSG_CONVERSION_H_

#include <sstream>
#include <string>

#include <diagnostic_msgs/KeyValue.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud.h>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/BumperState.h"
#include "bayes_imitation/arcos/arcos_driver.h"
#include "bayes_imitation/arcos/arcos_params.h"
#include "bayes_imitation/core/features/step_context.h"
#include "bayes_imitation/urg/urg_driver.h"

// Every conversion between ROS messages (REP-103: metres, radians) and the
// core's ARIA units (mm, deg), in one place as cartographer_ros keeps them.
namespace bayes_imitation {

// A ROS scan -> the core's Scan: ranges in mm, resampled to the paper's 161
// beams by nearest angle; time_s is the header stamp. REP-117: a reading
// below range_min is invalid (NaN), one beyond range_max had no echo within
// the sensor's range (+inf, which reads as kMaxRangeMm); NaN stays NaN and
// +inf stays +inf. A range_min / range_max that is not finite and positive
// is ignored (unset in the message).
Scan ScanFromLaserScan(const sensor_msgs::LaserScan& msg);

// The core's scan -> LaserScan in the paper's geometry (161 beams, -80..80
// deg), readings as they are (0 = an URG error code, below range_min).
sensor_msgs::LaserScan LaserScanFromScan(const Scan& scan, const ros::Time& stamp,
                                         const std::string& frame_id, double min_range_mm,
                                         double max_range_mm, double rate_hz);

// Twist (m/s, rad/s) <-> the core's translation mm/s and rotation deg/s.
Velocities VelocitiesFromTwist(const geometry_msgs::Twist& twist);
geometry_msgs::Twist TwistFromVelocities(const Velocities& velocities);
// The same with two numbers (kept for callers that hold them apart).
void TwistToMmDeg(const geometry_msgs::Twist& twist, double* trans_mm_s, double* rot_deg_s);
geometry_msgs::Twist TwistFromMmDeg(double trans_mm_s, double rot_deg_s);

// Yaw (rad) <-> quaternion about z.
geometry_msgs::Quaternion QuaternionFromYaw(double yaw_rad);
double YawFromQuaternion(const geometry_msgs::Quaternion& q);

// Poses in mm and deg, as logs and models keep them: an odometry message's,
// a Pose's (its yaw; initialpose), a Pose2D's (set_pose).
Pose2D PoseFromOdometry(const nav_msgs::Odometry& odom);
Pose2D PoseFromPoseMsg(const geometry_msgs::Pose& pose);
Pose2D PoseFromPose2DMsg(const geometry_msgs::Pose2D& pose);
// An Odometry message in `frame` for `child_frame` from a pose (mm, deg) and
// velocities (mm/s, deg/s).
nav_msgs::Odometry OdometryFromPose(const Pose2D& pose, const Velocities& velocities,
                                    const ros::Time& stamp, const std::string& frame,
                                    const std::string& child_frame);

// The tf transform odom -> base_link an Odometry message describes.
geometry_msgs::TransformStamped TransformFromOdometry(const nav_msgs::Odometry& odom);
// A tf transform parent -> child from a pose (mm, deg).
geometry_msgs::TransformStamped TransformFromPose(const Pose2D& pose, const ros::Time& stamp,
                                                 const std::string& parent, const std::string& child);
// A point (mm) in metres, z = 0.
geometry_msgs::Point PointFromMm(double x_mm, double y_mm);
// The two scalars of REP-103 from the core's units, for geometry built here
// and in the marker builders (rviz: metres, radians).
double MetresFromMm(double mm);
double RadiansFromDeg(double deg);

// The devices' readings as the drivers' nodes publish them.
// A full-resolution URG scan as a LaserScan in SI units; URG error codes
// (readings below DMIN) become NaN: the feature spec treats them as invalid.
sensor_msgs::LaserScan LaserScanFromFullScan(const urg::FullScan& scan, const std::string& frame_id);
// The sonar readings as a point cloud in the base frame: each transducer's
// echo point at its place on the ring (RosAria's sonar topic).
sensor_msgs::PointCloud SonarCloudFromStatus(const arcos::ArcosStatus& status,
                                             const arcos::ArcosParams& params, const std::string& frame,
                                             const ros::Time& stamp);
// The bumper bits as RosAria's BumperState: `front` and `rear` bumpers, bit i
// of each ring its i-th bumper.
BumperState BumperStateFromStatus(const arcos::ArcosStatus& status, int front, int rear,
                                  const ros::Time& stamp);

// One diagnostics value; numbers as operator<< writes them.
diagnostic_msgs::KeyValue DiagnosticEntry(const std::string& key, const std::string& value);
template <typename T>
diagnostic_msgs::KeyValue DiagnosticEntry(const std::string& key, T value) {
  std::ostringstream text;
  text << value;
  return DiagnosticEntry(key, text.str());
}

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ROS_MSG_CONVERSION_H_
