// imitation_node: learn (teleop + recording) or run (policy + takeover) mode.
// It only converts (ros/msg_conversion) and forwards: the core's
// ImitationRuntime (model or recorder, and the runtime Session: policy,
// takeover, pause, watchdog, limits) decides and records; this file
// publishes what it returns. Topics: scan, odom,
// teleop/cmd_vel -> cmd_vel, imitation/markers, imitation/explanation (run,
// latched, when it changes). Services (run): imitation/set_autonomy
// (SetBool), imitation/resume (Trigger). Parameters: imitation_options.h, README.
#include <atomic>
#include <csignal>
#include <memory>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/runtime/imitation_runtime.h"
#include "bayes_imitation/ros/msg_conversion.h"
#include "bayes_imitation/ros/node_params.h"
#include "bayes_imitation/ros/node_usage.h"
#include "src/ros/imitation_markers.h"
#include "src/ros/imitation_options.h"

namespace bayes_imitation {
namespace {

class ImitationNode {
 public:
  // Opens the log and, in run mode, loads the model (ImitationRuntime); throws naming the file.
  ImitationNode(const ImitationOptions& options, ros::NodeHandle nh) : options_(options), runtime_(options.runtime), nh_(nh) {
    ROS_INFO("%s", runtime_.description().c_str());
    const ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
    cmd_vel_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    if (options_.publish_markers) markers_ = nh_.advertise<visualization_msgs::MarkerArray>("imitation/markers", 2);
    subscribers_.push_back(nh_.subscribe("scan", 5, &ImitationNode::HandleScan, this, no_delay));
    subscribers_.push_back(nh_.subscribe("teleop/cmd_vel", 10, &ImitationNode::HandleOperator, this, no_delay));
    subscribers_.push_back(nh_.subscribe("odom", 10, &ImitationNode::HandleOdometry, this, no_delay));
    if (runtime_.features().NeedsOdometry()) ROS_INFO("Feature model %s needs nav_msgs/Odometry on odom", runtime_.features().Name().c_str());
    if (options_.runtime.mode == ImitationMode::kLearn) {
      ROS_INFO("Drive with: rosrun bayes_imitation teleop_keyboard _repeat_rate:=10 _key_timeout:=0 (a key keeps its motion until k)");
      return;
    }
    explanation_ = nh_.advertise<std_msgs::String>("imitation/explanation", 1, /*latch=*/true);
    services_.push_back(nh_.advertiseService("imitation/set_autonomy", &ImitationNode::HandleSetAutonomy, this));
    services_.push_back(nh_.advertiseService("imitation/resume", &ImitationNode::HandleResume, this));
    // A wall timer: it must fire while a stalled simulator or bag freezes /clock.
    watchdog_ = nh_.createWallTimer(ros::WallDuration(1.0 / options_.watchdog_rate_hz), &ImitationNode::HandleWatchdog, this);
    ROS_INFO("Running. Take over any time with: rosrun bayes_imitation teleop_keyboard (r resumes, p pauses)");
  }

  void StopRobot() { Publish(runtime_.Stop(ros::Time::now().toSec())); }
  int64_t records() const { return runtime_.records(); }

  bool LearnOnExit() {
    try {
      const std::string summary = runtime_.LearnOnExit();
      if (!summary.empty()) ROS_INFO("learn_on_exit: %s", summary.c_str());
      return true;
    } catch (const std::exception& e) {
      ROS_ERROR("learn_on_exit: %s; %s not written", e.what(), options_.runtime.model_path.c_str());
      return false;
    }
  }

 private:
  void Publish(const Velocities& command) { cmd_vel_.publish(TwistFromVelocities(command)); }

  void HandleOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
    odom_pose_ = PoseFromOdometry(*msg);
    odom_velocities_ = VelocitiesFromTwist(msg->twist.twist);
  }

  void HandleOperator(const geometry_msgs::Twist::ConstPtr& msg) {
    bool takes_over = false;
    Publish(runtime_.OnOperatorCommand(VelocitiesFromTwist(*msg), ros::Time::now().toSec(), &takes_over));
    if (takes_over) ROS_INFO("Operator takes over");
  }

  void HandleScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    const ros::Time now = ros::Time::now();
    Scan scan = ScanFromLaserScan(*msg);
    if (msg->header.stamp.isZero()) scan.time_s = now.toSec();  // the log's clock
    const ImitationStep step = runtime_.Step(scan, now.toSec(), ros::WallTime::now().toSec(), odom_pose_, odom_velocities_);
    if (step.step.command) Publish(*step.step.command);
    if (step.waiting_for_odometry) ROS_WARN_THROTTLE(1.0, "No odometry on odom yet: stopping");
    if (step.recording_zero_velocities) ROS_WARN_THROTTLE(5.0, "No odometry on odom yet: recording velocities 0");
    if (step.not_recorded) ROS_WARN_THROTTLE(1.0, "Non-finite or absurd velocity: scan not recorded");
    if (step.stop_no_cell) ROS_WARN_THROTTLE(1.0, "Scan has no cell (too few valid readings): stopping");
    // After the command went out: the view is not on the scan -> cmd_vel path.
    if (step.explanation) {
      std_msgs::String text;
      text.data = *step.explanation;
      explanation_.publish(text);
    }
    if (!options_.publish_markers || markers_.getNumSubscribers() == 0) return;
    markers_.publish(BuildImitationMarkers(ImitationMarkerView{
        *msg, scan, runtime_.features(), runtime_.table(), step.step, runtime_.session().policy(), runtime_.explainer(),
        runtime_.session().in_force(), options_.text_frame, options_.text_x_m, options_.text_y_m, options_.text_z_m,
        options_.place_frame}));
  }

  void HandleWatchdog(const ros::WallTimerEvent&) {
    if (!runtime_.WatchdogStop(ros::Time::now().toSec(), ros::WallTime::now().toSec())) return;
    ROS_WARN("No valid scan for %.2f s: stopping", options_.runtime.session.arbiter.scan_timeout_s);
    Publish(Velocities{});
  }

  bool HandleSetAutonomy(std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response) {
    return SetAutonomy(request.data, &response.success, &response.message);
  }
  bool HandleResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
    return SetAutonomy(true, &response.success, &response.message);
  }
  bool SetAutonomy(bool enabled, uint8_t* success, std::string* message) {
    runtime_.SetAutonomyEnabled(enabled);
    if (!enabled) StopRobot();
    *success = true;
    *message = enabled ? "autonomy resumed" : "autonomy paused";
    ROS_INFO("%s", message->c_str());
    return true;
  }

  const ImitationOptions options_;
  ImitationRuntime runtime_;
  ros::NodeHandle nh_;
  ros::Publisher cmd_vel_, markers_, explanation_;
  std::vector<ros::Subscriber> subscribers_;
  std::vector<ros::ServiceServer> services_;
  ros::WallTimer watchdog_;
  std::optional<Pose2D> odom_pose_;
  std::optional<Velocities> odom_velocities_;
};

std::atomic<bool> g_stop_requested{false};

// Our own handler instead of roscpp's: the node must still publish a last zero
// command after Ctrl-C, which roscpp's handler (shutdown at once) forbids.
void RequestStop(int) { g_stop_requested = true; }

constexpr char kUsage[] =
    "usage: rosrun bayes_imitation imitation_node [_mode:=learn|run] [_log:=FILE] "
    "[_model:=FILE] [_learn_on_exit:=true] [_feature_model:=NAME] [_velocity_source:=odom|command] ...\n"
    "Teaches (learn) or runs (run) the paper's imitation policy, with any feature model of\n"
    "docs/models.md (learn mode: _feature_model, default config; run mode: the model file's).\n"
    "Topics: scan, odom, teleop/cmd_vel -> cmd_vel, imitation/markers, and in run mode\n"
    "imitation/explanation (std_msgs/String: the cell and who taught it, docs/explain.md).\n"
    "Services (run): imitation/set_autonomy (std_srvs/SetBool), imitation/resume "
    "(std_srvs/Trigger).\n"
    "All parameters are listed in the README (section \"Teach and run\").\n";

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  using namespace bayes_imitation;
  if (PrintUsageIfAsked(argc, argv, kUsage)) return 0;
  ros::init(argc, argv, "imitation_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  // Kept for the whole run: when the last NodeHandle dies roscpp shuts down, and rosconsole with it.
  ros::NodeHandle private_node_handle("~");
  const auto read = ReadNodeOptions("imitation_node", [&] { return ReadImitationOptions(private_node_handle); });
  if (!read) return kBadParameterExit;
  const ImitationOptions& options = *read;
  ROS_INFO_STREAM("imitation_node options:\n" << ToString(options));
  std::unique_ptr<ImitationNode> node;
  try {
    node = std::make_unique<ImitationNode>(options, ros::NodeHandle());
  } catch (const std::exception& e) {
    ROS_FATAL("imitation_node: %s", e.what());
    return 1;
  }
  while (ros::ok() && !g_stop_requested) {
    // Wakes at once when a message arrives; the timeout only bounds how long a stop request waits.
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
  }
  node->StopRobot();
  ros::WallDuration(0.1).sleep();  // let the zero command leave before the sockets close
  ROS_INFO("imitation_node: %lld records in %s", static_cast<long long>(node->records()), options.runtime.log_path.c_str());
  const bool learned = node->LearnOnExit();  // before ros::shutdown(), which also ends rosconsole
  ros::shutdown();
  return learned ? 0 : 1;
}
