#ifndef BAYES_IMITATION_SRC_ROS_SIM_NODE_H_
#define BAYES_IMITATION_SRC_ROS_SIM_NODE_H_

#include <memory>
#include <optional>
#include <random>
#include <string>

#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include "bayes_imitation/sim/pacer.h"
#include "bayes_imitation/sim/scan_feed.h"
#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {

// Everything sim_node reads from the parameter server, read in one place.
struct SimNodeOptions {
  std::string world = "scenario1";  // name in worlds_dir or a path
  std::string worlds_dir;
  int seed = 0;
  std::optional<double> noise_stddev_mm;
  std::optional<double> dropout_probability;
  std::string start;             // start pose name ("" = the world's first)
  sim::OdometryOptions odometry;  // ~odometry_origin, ~odometry_scale_error (%), ~odometry_drift (deg/m)
  double speed = 1.0;            // times real time; 0 = as fast as possible (needs use_sim_time)
  double cmd_vel_timeout_s = 0.6;  // RosAria's watchdog
  double odom_rate_hz = 50.0;
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  bool use_sim_time = false;     // then the node publishes /clock
};

SimNodeOptions ReadSimNodeOptions(const ros::NodeHandle& private_nh);

// The ROS face of the simulator: converts cmd_vel into the HAL's mm/s and
// deg/s, steps the simulator with its fixed step, and publishes what a real
// P3DX + URG would (scan, odom + tf), plus ground truth (map -> odom, the
// ground_truth topic), bumps, the world as markers, and /clock in sim time.
class SimNode {
 public:
  SimNode(ros::NodeHandle nh, const SimNodeOptions& options);

  // Steps and publishes until shutdown.
  void Run();

 private:
  void OnCmdVel(const geometry_msgs::Twist& twist);
  void OnSetPose(const geometry_msgs::Pose2D& pose);
  void OnInitialPose(const geometry_msgs::PoseWithCovarianceStamped& pose);
  bool OnReset(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  bool LiftAndReplace(const Pose2D& pose, std::string* message);

  ros::Time Stamp() const;
  void PublishScan(const Scan& scan);
  void PublishOdometry();
  void PublishBumps();

  ros::NodeHandle nh_;
  SimNodeOptions options_;
  sim::WorldSpec world_;
  std::unique_ptr<sim::Simulator> sim_;
  int steps_per_odom_ = 1;
  ros::Time start_stamp_;
  double last_cmd_time_s_ = -1e9;
  bool moving_by_cmd_ = false;
  sim::ScanFeed scan_feed_;  // each new scan once, one per stamp
  size_t published_bumps_ = 0;
  bool last_bumped_ = false;
  std::mt19937_64 start_rng_;  // varied starts for reset to a start region

  ros::Publisher scan_pub_, odom_pub_, truth_pub_, bump_pub_, bumped_pub_, markers_pub_, clock_pub_;
  ros::Subscriber cmd_vel_sub_, set_pose_sub_, initial_pose_sub_;
  ros::ServiceServer reset_srv_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_SIM_NODE_H_
