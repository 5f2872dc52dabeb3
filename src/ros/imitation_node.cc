#include "src/ros/imitation_node.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <std_msgs/String.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/ros/msg_conversion.h"
#include "src/ros/imitation_markers.h"

namespace bayes_imitation {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

double YawDeg(const geometry_msgs::Quaternion& q) {
  return kRadToDeg * tf2::getYaw(tf2::Quaternion(q.x, q.y, q.z, q.w));
}

// The odometry pose in ARIA units (mm, deg), as logs and models keep it.
Pose2D OdometryPose(const nav_msgs::Odometry& odom) {
  const geometry_msgs::Pose& pose = odom.pose.pose;
  return {1000.0 * pose.position.x, 1000.0 * pose.position.y, YawDeg(pose.orientation)};
}

}  // namespace

ImitationNode::ImitationNode(const ImitationOptions& options, ros::NodeHandle node_handle)
    : options_(options),
      node_handle_(node_handle),
      arbiter_(options.arbiter),
      limiter_(options.limits) {
  const bool run = options_.mode == ImitationMode::kRun;
  if (run) {
    Model model = LoadModel(options_.model_path);  // throws ModelFileError naming file and line
    feature_model_ = model.shared_features();
    policy_ = std::make_unique<Policy>(feature_model_, model.table, options_.policy);
    explainer_ = std::make_unique<DecisionExplainer>(model);
    const std::string sessions =
        model.has_provenance ? std::to_string(model.inputs.size()) + " teaching session(s)"
                             : "no provenance (explanations say 'unknown')";
    ROS_INFO("Loaded %s: feature model %s, %d of %d cells seen, %s", options_.model_path.c_str(),
             model.feature_model_name().c_str(), model.table.SeenCells(), model.table.CellCount(),
             sessions.c_str());
    if (feature_model_->NeedsOdometry()) {
      ROS_INFO("Feature model %s bins the odometry pose: it needs nav_msgs/Odometry on '%s'",
               model.feature_model_name().c_str(), node_handle_.resolveName("odom").c_str());
    }
  } else {
    feature_model_ = CreateFeatureModel(options_.feature_model);  // checked by the options
    live_learner_ = std::make_unique<Learner>(feature_model_);
  }
  cone_view_ = feature_model_->ConeView();
  std::error_code no_file;
  const uintmax_t existing_bytes = std::filesystem::file_size(options_.log_path, no_file);
  if (!no_file && existing_bytes > 0 && !options_.overwrite_log) {
    throw std::runtime_error(options_.log_path +
                             ": log exists; choose another ~log or set ~overwrite_log");
  }
  log_ = std::make_unique<ScanLogWriter>(options_.log_path);  // throws naming the path

  const ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
  cmd_vel_publisher_ = node_handle_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  if (options_.publish_markers) {
    marker_publisher_ =
        node_handle_.advertise<visualization_msgs::MarkerArray>("imitation/markers", 2);
  }
  scan_subscriber_ =
      node_handle_.subscribe("scan", 5, &ImitationNode::HandleScan, this, no_delay);
  operator_subscriber_ = node_handle_.subscribe(
      "teleop/cmd_vel", 10, &ImitationNode::HandleOperatorCommand, this, no_delay);
  odom_subscriber_ =
      node_handle_.subscribe("odom", 10, &ImitationNode::HandleOdometry, this, no_delay);
  if (run) {
    explanation_publisher_ =
        node_handle_.advertise<std_msgs::String>("imitation/explanation", 1, /*latch=*/true);
    set_autonomy_server_ = node_handle_.advertiseService("imitation/set_autonomy",
                                                         &ImitationNode::HandleSetAutonomy, this);
    resume_server_ =
        node_handle_.advertiseService("imitation/resume", &ImitationNode::HandleResume, this);
    watchdog_timer_ = node_handle_.createTimer(ros::Duration(1.0 / options_.watchdog_rate_hz),
                                               &ImitationNode::HandleWatchdog, this);
    ROS_INFO("Running. Take over any time with: rosrun bayes_imitation teleop_keyboard "
             "(r resumes, p pauses)");
  } else {
    ROS_INFO("Recording to %s. Drive with: rosrun bayes_imitation teleop_keyboard "
             "_repeat_rate:=10 _key_timeout:=0 (a key keeps its motion until k)",
             options_.log_path.c_str());
  }
}

void ImitationNode::HandleOdometry(const nav_msgs::Odometry::ConstPtr& msg) { last_odom_ = *msg; }

void ImitationNode::HandleOperatorCommand(const geometry_msgs::Twist::ConstPtr& msg) {
  double trans = 0.0, rot = 0.0;
  TwistToMmDeg(*msg, &trans, &rot);
  if (options_.mode == ImitationMode::kRun) {
    const double now = ros::Time::now().toSec();
    if (arbiter_.CurrentDriver(now) != Driver::kOperator) ROS_INFO("Operator takes over");
    arbiter_.OnOperatorCommand(now);
  }
  limiter_.Clamp(trans, rot, &trans, &rot);
  PublishCommand(trans, rot);
}

void ImitationNode::HandleScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  const ros::Time now = ros::Time::now();
  const Scan scan = ScanFromLaserScan(*msg);
  std::optional<PolicyDecision> decision;
  Driver driver = Driver::kOperator;
  if (options_.mode == ImitationMode::kRun) {
    decision.emplace();
    driver = RunStep(scan, now, &*decision);
    if (driver == Driver::kOperator) Record(scan, msg->header.stamp);  // correction data
  } else {
    Record(scan, msg->header.stamp);
  }
  // After the command went out: the view is not on the scan -> cmd_vel path.
  if (decision) PublishExplanation(*decision);
  if (options_.publish_markers && marker_publisher_.getNumSubscribers() > 0) {
    PublishMarkers(scan, *msg, decision, driver);
  }
}

void ImitationNode::PublishExplanation(const PolicyDecision& decision) {
  std::string text = explainer_->Explain(decision);
  if (text == last_explanation_) return;
  std_msgs::String msg;
  msg.data = text;
  explanation_publisher_.publish(msg);
  last_explanation_ = std::move(text);
}

Driver ImitationNode::RunStep(const Scan& scan, const ros::Time& now, PolicyDecision* decision) {
  // The step's context (docs/models.md): odometry, the command in force,
  // and the time since the run's first scan.
  StepContext context;
  if (last_odom_) context.odometry = OdometryPose(*last_odom_);
  if (last_command_time_) context.previous = Velocities{limiter_.last_trans_mm_s(), limiter_.last_rot_deg_s()};
  if (!first_run_scan_) first_run_scan_ = now;
  context.run_time_s = (now - *first_run_scan_).toSec();
  if (feature_model_->NeedsOdometry() && !context.odometry) {
    ROS_WARN_THROTTLE(1.0, "Feature model %s needs odometry and none arrived on '%s': stopping",
                      feature_model_->Name().c_str(), node_handle_.resolveName("odom").c_str());
  }
  *decision = policy_->Decide(scan, context);
  if (decision->scan_cell) arbiter_.OnValidScan(now.toSec());
  const Driver driver = arbiter_.CurrentDriver(now.toSec());
  if (driver == Driver::kPaused) {
    PublishStop();
  } else if (driver == Driver::kRobot) {
    if (decision->source == PolicyDecision::Source::kStopNoCell) {
      ROS_WARN_THROTTLE(1.0, "Scan has no cell (too few valid readings): stopping");
      PublishStop();
    } else {
      // Ramp towards the sample; dt is capped so a long stop does not allow a jump.
      double dt = options_.arbiter.scan_timeout_s;
      if (last_command_time_) dt = std::min(dt, (now - *last_command_time_).toSec());
      double trans = 0.0, rot = 0.0;
      limiter_.Limit(decision->trans_mm_s, decision->rot_deg_s, dt, &trans, &rot);
      PublishCommand(trans, rot);
    }
  }
  return driver;
}

void ImitationNode::HandleWatchdog(const ros::TimerEvent&) {
  const double now = ros::Time::now().toSec();
  if (stopped_ || arbiter_.CurrentDriver(now) != Driver::kRobot) return;
  if (arbiter_.ScanWatchdogExpired(now)) {
    ROS_WARN("No valid scan for %.2f s: stopping", options_.arbiter.scan_timeout_s);
    PublishStop();
  }
}

bool ImitationNode::HandleSetAutonomy(std_srvs::SetBool::Request& request,
                                      std_srvs::SetBool::Response& response) {
  arbiter_.SetAutonomyEnabled(request.data);
  if (!request.data) PublishStop();
  response.success = true;
  response.message = request.data ? "autonomy resumed" : "autonomy paused";
  ROS_INFO("%s", response.message.c_str());
  return true;
}

bool ImitationNode::HandleResume(std_srvs::Trigger::Request&,
                                 std_srvs::Trigger::Response& response) {
  arbiter_.SetAutonomyEnabled(true);
  response.success = true;
  response.message = "autonomy resumed";
  ROS_INFO("%s", response.message.c_str());
  return true;
}

void ImitationNode::PublishCommand(double trans_mm_s, double rot_deg_s) {
  cmd_vel_publisher_.publish(TwistFromMmDeg(trans_mm_s, rot_deg_s));
  last_command_time_ = ros::Time::now();
  stopped_ = trans_mm_s == 0.0 && rot_deg_s == 0.0;
}

void ImitationNode::PublishStop() {
  limiter_.Reset();
  PublishCommand(0.0, 0.0);
}

void ImitationNode::StopRobot() { PublishStop(); }

void ImitationNode::Record(const Scan& scan, const ros::Time& stamp) {
  ScanLogRecord record;
  if (options_.velocity_source == VelocitySource::kOdometry) {
    if (last_odom_) {
      TwistToMmDeg(last_odom_->twist.twist, &record.trans_mm_s, &record.rot_deg_s);
    } else {
      ROS_WARN_THROTTLE(5.0, "No odometry on %s yet: recording velocities 0",
                        odom_subscriber_.getTopic().c_str());
    }
  } else {
    record.trans_mm_s = limiter_.last_trans_mm_s();
    record.rot_deg_s = limiter_.last_rot_deg_s();
  }
  if (!std::isfinite(record.trans_mm_s) || !std::isfinite(record.rot_deg_s)) {
    ROS_WARN_THROTTLE(1.0, "Non-finite velocity (%g mm/s, %g deg/s): scan not recorded",
                      record.trans_mm_s, record.rot_deg_s);
    return;
  }
  if (last_odom_) record.robot_global = OdometryPose(*last_odom_);
  const ros::Time time = stamp.isZero() ? ros::Time::now() : stamp;
  if (!log_start_) log_start_ = time;
  record.scan_id = next_scan_id_++;
  record.time_s = (time - *log_start_).toSec();
  record.scan = scan;
  record.scan.time_s = record.time_s;
  log_->Write(record);  // flushed: Ctrl-C or a crash loses nothing written
  ++records_written_;
  if (live_learner_) {
    live_learner_->Add(record.scan, live_context_.Next(record), record.trans_mm_s, record.rot_deg_s);
  }
}

void ImitationNode::PublishMarkers(const Scan& scan, const sensor_msgs::LaserScan& msg,
                                   const std::optional<PolicyDecision>& decision, Driver driver) {
  ImitationMarkerInput input;
  input.stamp = msg.header.stamp;
  if (!msg.header.frame_id.empty()) input.laser_frame = msg.header.frame_id;
  if (!options_.text_frame.empty()) input.text_frame = options_.text_frame;
  input.text_x_m = options_.text_x_m;
  input.text_y_m = options_.text_y_m;
  input.text_z_m = options_.text_z_m;
  if (cone_view_) input.features = cone_view_->ConesOf(scan);
  if (decision) {
    input.cell = decision->scan_cell;
  } else {
    input.cell =
        input.features ? std::optional<int>(input.features->cell) : feature_model_->Cell(scan);
  }
  if (input.cell) input.cell_description = feature_model_->DescribeCell(*input.cell);
  if (policy_ && !policy_->TrackerState().empty()) {
    input.cell_description += " | " + policy_->TrackerState();
  }
  const CellTable& table = policy_ ? policy_->table() : live_learner_->table();
  const std::optional<int> shown = decision ? decision->used_cell : input.cell;  // unset on back-off
  if (shown && table.At(*shown).translation_mm_s.n() > 0) input.stats = table.At(*shown);
  if (explainer_ && shown) input.taught_by = explainer_->TaughtBy(*shown);
  input.decision = decision;
  input.driver = driver;
  input.command_trans_mm_s = limiter_.last_trans_mm_s();
  input.command_rot_deg_s = limiter_.last_rot_deg_s();
  marker_publisher_.publish(BuildImitationMarkers(input));
}

bool ImitationNode::LearnOnExit() {
  if (options_.mode != ImitationMode::kLearn || !options_.learn_on_exit) return true;
  if (records_written_ == 0) {
    ROS_ERROR("learn_on_exit: no scan was recorded in %s; %s not written",
              options_.log_path.c_str(), options_.model_path.c_str());
    return false;
  }
  try {
    // Learn from the log as written (integer XY pairs), exactly as the learn
    // tool would from the same file: one teaching session, with provenance.
    ScanLogReader reader(options_.log_path);
    Model model(feature_model_);
    model.has_provenance = true;
    const ModelInput input = LearnSession(&reader, &model);
    SaveModel(options_.model_path, model);
    ROS_INFO("learn_on_exit: %s from %lld records (%lld without cell), %d cells seen",
             options_.model_path.c_str(), static_cast<long long>(input.records),
             static_cast<long long>(input.skipped_no_cell), model.table.SeenCells());
    return true;
  } catch (const std::exception& e) {
    ROS_ERROR("learn_on_exit failed: %s", e.what());
    return false;
  }
}

}  // namespace bayes_imitation
