#include "src/ros/imitation_node.h"

#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/io/model_file.h"
#include "src/ros/imitation_markers.h"

namespace bayes_imitation {

ImitationNode::ImitationNode(const ImitationOptions& options, ros::NodeHandle node_handle)
    : options_(options), nh_(node_handle) {
  const bool run = options_.mode == ImitationMode::kRun;
  std::unique_ptr<Policy> policy;
  if (run) {
    const Model model = LoadModel(options_.model_path);  // throws naming file and line
    feature_model_ = CreateFeatureModel(model.feature_model);
    if (!feature_model_) {
      throw std::runtime_error(options_.model_path + ": feature_model: unknown model '" + model.feature_model + "'");
    }
    policy = std::make_unique<Policy>(feature_model_, model.table, options_.policy);
    explainer_ = std::make_unique<DecisionExplainer>(model);
    ROS_INFO("Loaded %s: feature model %s, %d of %d cells seen, %s", options_.model_path.c_str(),
             model.feature_model.c_str(), model.table.SeenCells(), model.table.CellCount(),
             model.has_provenance ? (std::to_string(model.inputs.size()) + " teaching session(s)").c_str()
                                  : "no provenance (explanations say 'unknown')");
  } else {
    feature_model_ = CreateFeatureModel(options_.feature_model);  // checked by the options
  }
  recorder_ = std::make_unique<LogRecorder>(options_.log_path, options_.overwrite_log,
                                            run ? nullptr : feature_model_);
  session_ = std::make_unique<Session>(std::move(policy), options_.session, recorder_.get());
  const ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
  cmd_vel_publisher_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  if (options_.publish_markers) marker_publisher_ = nh_.advertise<visualization_msgs::MarkerArray>("imitation/markers", 2);
  scan_subscriber_ = nh_.subscribe("scan", 5, &ImitationNode::HandleScan, this, no_delay);
  operator_subscriber_ = nh_.subscribe("teleop/cmd_vel", 10, &ImitationNode::HandleOperatorCommand, this, no_delay);
  odom_subscriber_ = nh_.subscribe("odom", 10, &ImitationNode::HandleOdometry, this, no_delay);
  if (feature_model_->NeedsOdometry()) {
    ROS_INFO("Feature model %s bins the odometry pose: it needs nav_msgs/Odometry on '%s'",
             feature_model_->Name().c_str(), odom_subscriber_.getTopic().c_str());
  }
  if (run) {
    explanation_publisher_ = nh_.advertise<std_msgs::String>("imitation/explanation", 1, /*latch=*/true);
    set_autonomy_server_ = nh_.advertiseService("imitation/set_autonomy", &ImitationNode::HandleSetAutonomy, this);
    resume_server_ = nh_.advertiseService("imitation/resume", &ImitationNode::HandleResume, this);
    watchdog_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / options_.watchdog_rate_hz),
                                          &ImitationNode::HandleWatchdog, this);
    ROS_INFO("Running. Take over any time with: rosrun bayes_imitation teleop_keyboard (r resumes, p pauses)");
  } else {
    ROS_INFO("Recording to %s. Drive with: rosrun bayes_imitation teleop_keyboard _repeat_rate:=10 "
             "_key_timeout:=0 (a key keeps its motion until k)", options_.log_path.c_str());
  }
}

void ImitationNode::HandleOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  odom_pose_ = PoseFromOdometry(*msg);
  odom_velocities_ = VelocitiesFromTwist(msg->twist.twist);
}

void ImitationNode::HandleOperatorCommand(const geometry_msgs::Twist::ConstPtr& msg) {
  const double now = ros::Time::now().toSec();
  if (session_->policy() && session_->CurrentDriver(now) != Driver::kOperator) ROS_INFO("Operator takes over");
  Publish(session_->OnOperatorCommand(VelocitiesFromTwist(*msg), now));
}

void ImitationNode::HandleScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  const ros::Time now = ros::Time::now();
  Scan scan = ScanFromLaserScan(*msg);
  if (msg->header.stamp.isZero()) scan.time_s = now.toSec();  // the log's clock
  if (session_->policy() && feature_model_->NeedsOdometry() && !odom_pose_) {
    ROS_WARN_THROTTLE(1.0, "Feature model %s needs odometry and none arrived on '%s': stopping",
                      feature_model_->Name().c_str(), odom_subscriber_.getTopic().c_str());
  }
  if (!session_->policy() && options_.velocity_source == VelocitySource::kOdometry && !odom_velocities_) {
    ROS_WARN_THROTTLE(5.0, "No odometry on %s yet: recording velocities 0", odom_subscriber_.getTopic().c_str());
  }
  StepInput input;
  input.scan = &scan;
  input.time_s = now.toSec();
  input.steady_s = ros::WallTime::now().toSec();
  input.odometry = odom_pose_;
  if (options_.velocity_source == VelocitySource::kOdometry) input.recorded = odom_velocities_.value_or(Velocities{});
  const int64_t skipped = recorder_->skipped_non_finite();
  const StepResult step = session_->Step(input);
  if (step.command) Publish(*step.command);
  if (recorder_->skipped_non_finite() > skipped) ROS_WARN_THROTTLE(1.0, "Non-finite velocity: scan not recorded");
  if (step.driver == Driver::kRobot && step.decision->source == PolicyDecision::Source::kStopNoCell) {
    ROS_WARN_THROTTLE(1.0, "Scan has no cell (too few valid readings): stopping");
  }
  // After the command went out: the view is not on the scan -> cmd_vel path.
  if (explainer_ && step.decision) {
    std::string text = explainer_->Explain(*step.decision);
    if (text != last_explanation_) {
      std_msgs::String explanation;
      explanation.data = text;
      explanation_publisher_.publish(explanation);
      last_explanation_ = std::move(text);
    }
  }
  if (options_.publish_markers && marker_publisher_.getNumSubscribers() > 0) {
    const CellTable& table = session_->policy() ? session_->policy()->table() : *recorder_->live_table();
    marker_publisher_.publish(BuildImitationMarkers(ImitationMarkerView{
        *msg, scan, *feature_model_, table, step, session_->policy(), explainer_.get(), session_->in_force(),
        options_.text_frame, options_.text_x_m, options_.text_y_m, options_.text_z_m}));
  }
}

void ImitationNode::HandleWatchdog(const ros::WallTimerEvent&) {
  if (session_->WatchdogStop(ros::Time::now().toSec(), ros::WallTime::now().toSec())) {
    ROS_WARN("No valid scan for %.2f s: stopping", options_.session.arbiter.scan_timeout_s);
    Publish(Velocities{});
  }
}

bool ImitationNode::HandleSetAutonomy(std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response) {
  session_->SetAutonomyEnabled(request.data);
  if (!request.data) Publish(session_->Stop(ros::Time::now().toSec()));
  response.success = true;
  response.message = request.data ? "autonomy resumed" : "autonomy paused";
  ROS_INFO("%s", response.message.c_str());
  return true;
}

bool ImitationNode::HandleResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  session_->SetAutonomyEnabled(true);
  response.success = true;
  response.message = "autonomy resumed";
  ROS_INFO("%s", response.message.c_str());
  return true;
}

void ImitationNode::StopRobot() { Publish(session_->Stop(ros::Time::now().toSec())); }

bool ImitationNode::LearnOnExit() {
  if (options_.mode != ImitationMode::kLearn || !options_.learn_on_exit) return true;
  if (recorder_->records() == 0) {
    ROS_ERROR("learn_on_exit: no scan was recorded in %s; %s not written", options_.log_path.c_str(),
              options_.model_path.c_str());
    return false;
  }
  try {
    // From the log as written, exactly as the learn tool would: one teaching session with provenance.
    ScanLogReader reader(options_.log_path);
    Model model;
    model.feature_model = feature_model_->Name();
    model.table = CellTable(feature_model_->CellCount());
    model.has_provenance = true;
    const ModelInput input = LearnSession(&reader, *feature_model_, &model);
    SaveModel(options_.model_path, model);
    ROS_INFO("learn_on_exit: %s from %lld records (%lld without cell), %d cells seen", options_.model_path.c_str(),
             static_cast<long long>(input.records), static_cast<long long>(input.skipped_no_cell),
             model.table.SeenCells());
    return true;
  } catch (const std::exception& e) {
    ROS_ERROR("learn_on_exit failed: %s", e.what());
    return false;
  }
}

}  // namespace bayes_imitation
