// imitation_node: learn (teleop + recording) or run (policy + takeover) mode.
// It only converts (ros/msg_conversion) and forwards: the runtime Session of
// the core decides (policy, takeover, pause, watchdog, limits) and records
// (LogRecorder); this file publishes what it returns. Topics: scan, odom,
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

#include "bayes_imitation/core/explain/explain.h"
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/runtime/log_recorder.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/ros/msg_conversion.h"
#include "bayes_imitation/ros/node_params.h"
#include "bayes_imitation/ros/node_usage.h"
#include "src/ros/imitation_markers.h"
#include "src/ros/imitation_options.h"

namespace bayes_imitation {
namespace {

class ImitationNode {
 public:
  // Opens the log and, in run mode, loads the model; throws naming the file.
  ImitationNode(const ImitationOptions& options, ros::NodeHandle nh) : options_(options), nh_(nh) {
    const bool run = options_.mode == ImitationMode::kRun;
    std::unique_ptr<Policy> policy;
    if (run) {
      const Model model = LoadModel(options_.model_path);  // throws naming file and line
      feature_model_ = model.shared_features();
      policy = std::make_unique<Policy>(feature_model_, model.table, options_.policy);
      explainer_ = std::make_unique<DecisionExplainer>(model);
      ROS_INFO("Loaded %s: feature model %s, %d of %d cells seen, %s", options_.model_path.c_str(),
               model.feature_model_name().c_str(), model.table.SeenCells(), model.table.CellCount(),
               model.has_provenance ? (std::to_string(model.inputs.size()) + " teaching session(s)").c_str()
                                    : "no provenance (explanations say 'unknown')");
    } else {
      feature_model_ = CreateFeatureModel(options_.feature_model);  // checked by the options
    }
    recorder_ = std::make_unique<LogRecorder>(options_.log_path, options_.overwrite_log, run ? nullptr : feature_model_);
    session_ = std::make_unique<Session>(std::move(policy), options_.session, recorder_.get());
    const ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
    cmd_vel_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    if (options_.publish_markers) markers_ = nh_.advertise<visualization_msgs::MarkerArray>("imitation/markers", 2);
    subscribers_.push_back(nh_.subscribe("scan", 5, &ImitationNode::HandleScan, this, no_delay));
    subscribers_.push_back(nh_.subscribe("teleop/cmd_vel", 10, &ImitationNode::HandleOperator, this, no_delay));
    subscribers_.push_back(nh_.subscribe("odom", 10, &ImitationNode::HandleOdometry, this, no_delay));
    if (feature_model_->NeedsOdometry()) ROS_INFO("Feature model %s needs nav_msgs/Odometry on odom", feature_model_->Name().c_str());
    if (!run) {
      ROS_INFO("Recording to %s. Drive with: rosrun bayes_imitation teleop_keyboard _repeat_rate:=10 "
               "_key_timeout:=0 (a key keeps its motion until k)", options_.log_path.c_str());
      return;
    }
    explanation_ = nh_.advertise<std_msgs::String>("imitation/explanation", 1, /*latch=*/true);
    services_.push_back(nh_.advertiseService("imitation/set_autonomy", &ImitationNode::HandleSetAutonomy, this));
    services_.push_back(nh_.advertiseService("imitation/resume", &ImitationNode::HandleResume, this));
    // A wall timer: it must fire while a stalled simulator or bag freezes /clock.
    watchdog_ = nh_.createWallTimer(ros::WallDuration(1.0 / options_.watchdog_rate_hz), &ImitationNode::HandleWatchdog, this);
    ROS_INFO("Running. Take over any time with: rosrun bayes_imitation teleop_keyboard (r resumes, p pauses)");
  }

  void StopRobot() { Publish(session_->Stop(ros::Time::now().toSec())); }
  int64_t records() const { return recorder_->records(); }

  // Learn mode with learn_on_exit: the model from the log as written, as the learn tool would.
  bool LearnOnExit() {
    if (options_.mode != ImitationMode::kLearn || !options_.learn_on_exit) return true;
    try {
      if (recorder_->records() == 0) throw std::runtime_error("no scan was recorded in " + options_.log_path);
      ScanLogReader reader(options_.log_path);
      Model model(feature_model_);
      model.has_provenance = true;
      const ModelInput input = LearnSession(&reader, &model);
      SaveModel(options_.model_path, model);
      ROS_INFO("learn_on_exit: %s from %lld records (%lld without cell), %d cells seen", options_.model_path.c_str(),
               static_cast<long long>(input.records), static_cast<long long>(input.skipped_no_cell),
               model.table.SeenCells());
      return true;
    } catch (const std::exception& e) {
      ROS_ERROR("learn_on_exit: %s; %s not written", e.what(), options_.model_path.c_str());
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
    const double now = ros::Time::now().toSec();
    if (session_->policy() && session_->CurrentDriver(now) != Driver::kOperator) ROS_INFO("Operator takes over");
    Publish(session_->OnOperatorCommand(VelocitiesFromTwist(*msg), now));
  }

  void HandleScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    const ros::Time now = ros::Time::now();
    Scan scan = ScanFromLaserScan(*msg);
    if (msg->header.stamp.isZero()) scan.time_s = now.toSec();  // the log's clock
    const bool learn = !session_->policy();
    if (!learn && feature_model_->NeedsOdometry() && !odom_pose_) ROS_WARN_THROTTLE(1.0, "No odometry on odom yet: stopping");
    const bool odom_velocities = options_.velocity_source == VelocitySource::kOdometry;
    if (learn && odom_velocities && !odom_velocities_) ROS_WARN_THROTTLE(5.0, "No odometry on odom yet: recording velocities 0");
    StepInput input;
    input.scan = &scan;
    input.time_s = now.toSec();
    input.steady_s = ros::WallTime::now().toSec();
    input.odometry = odom_pose_;
    if (odom_velocities) input.recorded = odom_velocities_.value_or(Velocities{});
    const int64_t skipped = recorder_->skipped_non_finite();
    const StepResult step = session_->Step(input);
    if (step.command) Publish(*step.command);
    if (recorder_->skipped_non_finite() > skipped) ROS_WARN_THROTTLE(1.0, "Non-finite velocity: scan not recorded");
    if (step.driver == Driver::kRobot && step.decision->source == PolicyDecision::Source::kStopNoCell) {
      ROS_WARN_THROTTLE(1.0, "Scan has no cell (too few valid readings): stopping");
    }
    // After the command went out: the view is not on the scan -> cmd_vel path.
    if (explainer_ && step.decision) {
      std_msgs::String text;
      text.data = explainer_->Explain(*step.decision);
      if (text.data != last_explanation_) explanation_.publish(text);
      last_explanation_ = text.data;
    }
    if (!options_.publish_markers || markers_.getNumSubscribers() == 0) return;
    const CellTable& table = learn ? *recorder_->live_table() : session_->policy()->table();
    markers_.publish(BuildImitationMarkers(ImitationMarkerView{
        *msg, scan, *feature_model_, table, step, session_->policy(), explainer_.get(), session_->in_force(),
        options_.text_frame, options_.text_x_m, options_.text_y_m, options_.text_z_m}));
  }

  void HandleWatchdog(const ros::WallTimerEvent&) {
    if (!session_->WatchdogStop(ros::Time::now().toSec(), ros::WallTime::now().toSec())) return;
    ROS_WARN("No valid scan for %.2f s: stopping", options_.session.arbiter.scan_timeout_s);
    Publish(Velocities{});
  }

  bool HandleSetAutonomy(std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response) {
    session_->SetAutonomyEnabled(request.data);
    if (!request.data) StopRobot();
    response.success = true;
    response.message = request.data ? "autonomy resumed" : "autonomy paused";
    ROS_INFO("%s", response.message.c_str());
    return true;
  }

  bool HandleResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
    session_->SetAutonomyEnabled(true);
    response.success = true;
    response.message = "autonomy resumed";
    ROS_INFO("%s", response.message.c_str());
    return true;
  }

  const ImitationOptions options_;
  ros::NodeHandle nh_;
  std::shared_ptr<const FeatureModelInterface> feature_model_;
  std::unique_ptr<DecisionExplainer> explainer_;  // run mode only
  std::unique_ptr<LogRecorder> recorder_;
  std::unique_ptr<Session> session_;
  ros::Publisher cmd_vel_, markers_, explanation_;
  std::vector<ros::Subscriber> subscribers_;
  std::vector<ros::ServiceServer> services_;
  ros::WallTimer watchdog_;
  std::optional<Pose2D> odom_pose_;
  std::optional<Velocities> odom_velocities_;
  std::string last_explanation_;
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
  ImitationOptions options;
  std::unique_ptr<ImitationNode> node;
  try {
    options = ReadImitationOptions(private_node_handle);
    ROS_INFO_STREAM("imitation_node options:\n" << ToString(options));
    node = std::make_unique<ImitationNode>(options, ros::NodeHandle());
  } catch (const ParameterError& e) {
    ROS_FATAL("imitation_node: %s", e.what());
    return kBadParameterExit;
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
  ROS_INFO("imitation_node: %lld records in %s", static_cast<long long>(node->records()), options.log_path.c_str());
  const bool learned = node->LearnOnExit();  // before ros::shutdown(), which also ends rosconsole
  ros::shutdown();
  return learned ? 0 : 1;
}
