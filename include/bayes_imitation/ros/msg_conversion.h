#ifndef BAYES_IMITATION_ROS_MSG_CONVERSION_H_
#define BAYES_IMITATION_ROS_MSG_CONVERSION_H_

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>

#include <string>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// Converts a ROS scan (REP-103: metres, radians) into the core's Scan: ranges
// in mm, resampled to the paper's 161 beams by nearest angle. NaN stays NaN
// (invalid), +inf stays +inf (reads as 3995 mm). time_s is the header stamp.
Scan ScanFromLaserScan(const sensor_msgs::LaserScan& msg);

// Twist (m/s, rad/s) -> the core's translation mm/s and rotation deg/s.
void TwistToMmDeg(const geometry_msgs::Twist& twist, double* trans_mm_s, double* rot_deg_s);

// The core's translation mm/s and rotation deg/s -> Twist (m/s, rad/s).
geometry_msgs::Twist TwistFromMmDeg(double trans_mm_s, double rot_deg_s);

// An odometry pose (mm, deg) and the measured velocities (mm/s, deg/s) ->
// Odometry in `odom_frame` with child `base_frame` (REP-103 units).
nav_msgs::Odometry OdometryFromPose(const Pose2D& pose, double trans_mm_s, double rot_deg_s,
                                    const ros::Time& stamp, const std::string& odom_frame,
                                    const std::string& base_frame);

// The tf transform odom -> base_link an Odometry message describes.
geometry_msgs::TransformStamped TransformFromOdometry(const nav_msgs::Odometry& odom);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ROS_MSG_CONVERSION_H_
