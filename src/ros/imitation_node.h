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

#include "bayes_imitation/core/explain/explain.h"
#include "bayes_imitation/core/runtime/log_recorder.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/ros/msg_conversion.h"
#include "src/ros/imitation_options.h"

namespace bayes_imitation {

// The ROS side of teaching and running: converts scans, odometry and operator
// commands (ros/msg_conversion), forwards them to the core's runtime Session
// (policy, takeover, watchdog, limits, recording) and publishes its commands
// on cmd_vel, the rviz markers and, in run mode, imitation/explanation
// (std_msgs/String, latched, when it changes: the cell and who taught it).
// Services: imitation/set_autonomy (SetBool: pause / resume),
// imitation/resume (Trigger: end the operator's takeover now).
class ImitationNode {
 public:
  // Opens the log and, in run mode, loads the model; throws naming the file.
  ImitationNode(const ImitationOptions& options, ros::NodeHandle node_handle);

  void StopRobot();   // a last zero command; call before ros::shutdown()
  bool LearnOnExit();  // learn mode with learn_on_exit: model_path from the log
  int64_t records_written() const { return recorder_->records(); }

 private:
  void HandleScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void HandleOperatorCommand(const geometry_msgs::Twist::ConstPtr& msg);
  void HandleOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  bool HandleSetAutonomy(std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response);
  bool HandleResume(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  void HandleWatchdog(const ros::WallTimerEvent& event);
  void Publish(const Velocities& command) { cmd_vel_publisher_.publish(TwistFromVelocities(command)); }

  const ImitationOptions options_;
  ros::NodeHandle nh_;
  std::shared_ptr<const FeatureModelInterface> feature_model_;
  std::unique_ptr<DecisionExplainer> explainer_;  // run mode only
  std::unique_ptr<LogRecorder> recorder_;
  std::unique_ptr<Session> session_;
  ros::Publisher cmd_vel_publisher_, marker_publisher_, explanation_publisher_;
  ros::Subscriber scan_subscriber_, operator_subscriber_, odom_subscriber_;
  ros::ServiceServer set_autonomy_server_, resume_server_;
  ros::WallTimer watchdog_timer_;  // wall clock: it must fire while /clock is frozen
  std::optional<Pose2D> odom_pose_;
  std::optional<Velocities> odom_velocities_;
  std::string last_explanation_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_IMITATION_NODE_H_
