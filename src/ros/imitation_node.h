#ifndef BAYES_IMITATION_SRC_ROS_IMITATION_NODE_H_
#define BAYES_IMITATION_SRC_ROS_IMITATION_NODE_H_

#include <memory>
#include <optional>
#include <string>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include "bayes_imitation/core/runtime/drive_arbiter.h"
#include "bayes_imitation/core/explain/explain.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/features/cone_view.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/runtime/velocity_limiter.h"
#include "src/ros/imitation_options.h"

namespace bayes_imitation {

// The ROS side of teaching and running: converts scans, odometry and operator
// commands, hands them to the core (log writer, policy, drive arbiter,
// velocity limiter) and publishes cmd_vel and the rviz markers.
//
// Topics: scan, odom, teleop/cmd_vel in; cmd_vel, imitation/markers out, and
// in run mode imitation/explanation (std_msgs/String, latched, sent when it
// changes): which cell the command came from and which teaching sessions
// taught it (DecisionExplainer), also shown in the rviz text.
// Services: imitation/set_autonomy (SetBool: pause / resume),
// imitation/resume (Trigger: end the operator's takeover now).
class ImitationNode {
 public:
  // Opens the log and, in run mode, loads the model. Throws std::runtime_error
  // (ModelFileError, ...) with the file and reason when that fails.
  ImitationNode(const ImitationOptions& options, ros::NodeHandle node_handle);
  ImitationNode(const ImitationNode&) = delete;
  ImitationNode& operator=(const ImitationNode&) = delete;

  // Sends a last zero command. Call before ros::shutdown().
  void StopRobot();
  // Learns options.model_path from the log when learn_on_exit is set (learn
  // mode). Needs no ROS. Returns false (after logging why) on failure.
  bool LearnOnExit();

  int64_t records_written() const { return records_written_; }

 private:
  void HandleScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void HandleOperatorCommand(const geometry_msgs::Twist::ConstPtr& msg);
  void HandleOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  bool HandleSetAutonomy(std_srvs::SetBool::Request& request,
                         std_srvs::SetBool::Response& response);
  bool HandleResume(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  void HandleWatchdog(const ros::TimerEvent& event);

  // Decides and publishes for one run-mode scan; returns who drove.
  Driver RunStep(const Scan& scan, const ros::Time& now, PolicyDecision* decision);
  void PublishCommand(double trans_mm_s, double rot_deg_s);
  void PublishStop();
  // Appends one record: the scan and the velocities of the chosen source.
  void Record(const Scan& scan, const ros::Time& stamp);
  void PublishMarkers(const Scan& scan, const sensor_msgs::LaserScan& msg,
                      const std::optional<PolicyDecision>& decision, Driver driver);
  // Publishes the explanation of `decision` when it differs from the last one.
  void PublishExplanation(const PolicyDecision& decision);

  const ImitationOptions options_;
  ros::NodeHandle node_handle_;
  std::shared_ptr<const FeatureModelInterface> feature_model_;
  const ConeViewInterface* cone_view_ = nullptr;    // the rviz cones; null for other models
  std::unique_ptr<Policy> policy_;                  // run mode only
  std::unique_ptr<DecisionExplainer> explainer_;    // run mode only
  std::unique_ptr<Learner> live_learner_;           // learn mode: statistics shown in rviz
  std::unique_ptr<ScanLogWriter> log_;
  DriveArbiter arbiter_;
  VelocityLimiter limiter_;

  ros::Publisher cmd_vel_publisher_;
  ros::Publisher marker_publisher_;
  ros::Publisher explanation_publisher_;
  ros::Subscriber scan_subscriber_;
  ros::Subscriber operator_subscriber_;
  ros::Subscriber odom_subscriber_;
  ros::ServiceServer set_autonomy_server_;
  ros::ServiceServer resume_server_;
  ros::Timer watchdog_timer_;

  std::optional<nav_msgs::Odometry> last_odom_;
  std::optional<ros::Time> log_start_;
  std::optional<ros::Time> last_command_time_;
  std::optional<ros::Time> first_run_scan_;  // run mode: the run clock of the step context
  LogContext live_context_;                  // learn mode: the step context of each record
  std::string last_explanation_;
  bool stopped_ = true;  // the last command sent was a stop (or none was sent)
  int64_t records_written_ = 0;
  int64_t next_scan_id_ = 1;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_IMITATION_NODE_H_
