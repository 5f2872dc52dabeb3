#include "p3dx_base_node.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>

#include "bayes_imitation/core/io/robot_params.h"
#include "bayes_imitation/ros/msg_conversion.h"
#include "bayes_imitation/ros/node_params.h"

namespace bayes_imitation {
P3dxNodeOptions ReadP3dxNodeOptions(const ros::NodeHandle& pnh, const std::string& default_robot_file,
                                    arcos::ArcosParams* params) {
  const ParamReader p(pnh);
  P3dxNodeOptions o;
  arcos::ArcosDriverOptions& d = o.driver;
  d.port = p.String("port", d.port);
  d.baud = p.Int("baud", d.baud);
  d.command_timeout_s = p.Number("cmd_vel_timeout", d.command_timeout_s);
  o.robot_file = p.String("robot_file", default_robot_file);
  o.odom_frame = p.String("odom_frame", o.odom_frame);
  o.base_frame = p.String("base_frame", o.base_frame);
  o.publish_tf = p.Bool("publish_tf", o.publish_tf);
  d.sip_timeout_s = p.Number("sip_timeout", d.sip_timeout_s);
  d.reconnect_max_s = p.Number("reconnect_max", d.reconnect_max_s);
  o.diagnostics_period_s = p.Number("diagnostics_period", o.diagnostics_period_s, NumberRange::kPositive);
  if (o.robot_file.empty()) p.Fail("robot_file", "is empty");
  if (o.odom_frame.empty()) p.Fail("odom_frame", "is empty");
  if (o.base_frame.empty()) p.Fail("base_frame", "is empty");
  try {
    d = arcos::WithRobotLimits(d, LoadRobotParams(o.robot_file));
    *params = arcos::LoadArcosParams(o.robot_file);
  } catch (const std::exception& e) {
    p.Fail("robot_file", e.what());
  }
  d.reconnect_max_s = std::max(d.reconnect_max_s, d.reconnect_initial_s);
  // The driver's own rules (baud rates, timeouts) name the parameter.
  const std::string error = arcos::ValidateOptions(d);
  if (!error.empty()) throw ParameterError(pnh.getNamespace() + ": " + error);
  return o;
}

diagnostic_msgs::DiagnosticStatus ToDiagnosticStatus(const arcos::ArcosStatus& now,
                                                     const arcos::ArcosStatus& previous) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "p3dx_base_node: Pioneer base (ARCOS)";
  status.hardware_id = now.identity.name.empty() ? now.port : now.identity.name;
  const int64_t dropped = (now.bad_checksum + now.truncated + now.malformed) -
                          (previous.bad_checksum + previous.truncated + previous.malformed);
  if (now.state != arcos::ArcosDriverState::kConnected) {
    status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    status.message = std::string("Not connected: ") + arcos::ToString(now.state) +
                     (now.last_error.empty() ? "" : " (" + now.last_error + ")");
  } else if (dropped > 0) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = "Connected, " + std::to_string(dropped) + " packet(s) dropped";
  } else if (now.left_stalled || now.right_stalled) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = "Connected, wheels stalled";
  } else if (!now.motors_enabled) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = "Connected, motors disabled";
  } else {
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.message = "Connected";
  }
  status.values = {
      DiagnosticEntry("Port", now.port),
      DiagnosticEntry("State", arcos::ToString(now.state)),
      DiagnosticEntry("Robot Name", now.identity.name),
      DiagnosticEntry("Robot Class", now.identity.robot_class),
      DiagnosticEntry("Robot Subclass", now.identity.subclass),
      DiagnosticEntry("Battery (V)", now.battery_v),
      DiagnosticEntry("Motors Enabled", now.motors_enabled ? "true" : "false"),
      DiagnosticEntry("Left Stalled", now.left_stalled ? "true" : "false"),
      DiagnosticEntry("Right Stalled", now.right_stalled ? "true" : "false"),
      DiagnosticEntry("SIPs", now.sips),
      DiagnosticEntry("Dropped (checksum)", now.bad_checksum),
      DiagnosticEntry("Dropped (truncated)", now.truncated),
      DiagnosticEntry("Dropped (malformed)", now.malformed),
      DiagnosticEntry("Garbage Bytes", now.skipped_bytes),
      DiagnosticEntry("Timeouts", now.timeouts),
      DiagnosticEntry("I/O Errors", now.io_errors),
      DiagnosticEntry("Connects", now.connects),
      DiagnosticEntry("Connect Failures", now.connect_failures),
      DiagnosticEntry("Found Open", now.already_open),
      DiagnosticEntry("Watchdog Stops", now.watchdog_stops),
      DiagnosticEntry("Last Reconnect (s)", now.last_reconnect_s),
      DiagnosticEntry("Seconds Since Last SIP", now.seconds_since_last_sip),
      DiagnosticEntry("Last Error", now.last_error),
  };
  return status;
}

P3dxBaseNode::P3dxBaseNode(ros::NodeHandle nh, P3dxNodeOptions options, arcos::ArcosParams params)
    : options_(std::move(options)), params_(std::move(params)), nh_(nh) {
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
  battery_pub_ = nh_.advertise<std_msgs::Float64>("battery_voltage", 10);
  motors_pub_ = nh_.advertise<std_msgs::Bool>("motors_state", 5, /*latch=*/true);
  bumper_pub_ = nh_.advertise<BumperState>("bumper_state", 10);
  sonar_pub_ = nh_.advertise<sensor_msgs::PointCloud>("sonar", 10);
  diagnostics_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  driver_ = std::make_unique<arcos::ArcosDriver>(
      options_.driver, params_, [this](const arcos::ArcosStatus& s) { PublishSip(s); });
  // Commands go straight to the driver thread (no queue behind a spinner).
  cmd_vel_sub_ = nh_.subscribe("cmd_vel", 1, &P3dxBaseNode::HandleCmdVel, this,
                               ros::TransportHints().tcpNoDelay());
  ros::NodeHandle pnh("~");
  enable_srv_ = pnh.advertiseService("enable_motors", &P3dxBaseNode::EnableMotors, this);
  disable_srv_ = pnh.advertiseService("disable_motors", &P3dxBaseNode::DisableMotors, this);
  driver_->Start();
  diagnostics_timer_ = nh_.createWallTimer(ros::WallDuration(options_.diagnostics_period_s),
                                           &P3dxBaseNode::PublishDiagnostics, this);
}

P3dxBaseNode::~P3dxBaseNode() {
  diagnostics_timer_.stop();
  driver_->Stop();  // zero, CLOSE
}

void P3dxBaseNode::HandleCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  const Velocities command = VelocitiesFromTwist(*msg);
  driver_->SetVelocities(command.trans_mm_s, command.rot_deg_s);
}

void P3dxBaseNode::PublishSip(const arcos::ArcosStatus& s) {
  // Runs in the driver thread; Publisher::publish and sendTransform are thread-safe.
  const ros::Time stamp = ros::Time::now();
  const nav_msgs::Odometry odom = OdometryFromPose(s.pose, {s.vel_mm_s, s.rot_vel_deg_s}, stamp,
                                                   options_.odom_frame, options_.base_frame);
  odom_pub_.publish(odom);
  if (options_.publish_tf) tf_.sendTransform(TransformFromPose(s.pose, stamp, options_.odom_frame, options_.base_frame));
  std_msgs::Float64 battery;
  battery.data = s.battery_v;
  battery_pub_.publish(battery);
  std_msgs::Bool motors;
  motors.data = s.motors_enabled;
  motors_pub_.publish(motors);
  bumper_pub_.publish(BumperStateFromStatus(s, options_.front_bumpers, options_.rear_bumpers, stamp));
  sonar_pub_.publish(SonarCloudFromStatus(s, params_, options_.base_frame, stamp));
}

void P3dxBaseNode::PublishDiagnostics(const ros::WallTimerEvent&) {
  const arcos::ArcosStatus now = driver_->Status();
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  array.status.push_back(ToDiagnosticStatus(now, previous_));
  diagnostics_pub_.publish(array);
  if (now.connects != previous_.connects) {
    ROS_INFO("p3dx_base_node: connected to %s %s '%s' on %s (connection %ld)",
             now.identity.robot_class.c_str(), now.identity.subclass.c_str(),
             now.identity.name.c_str(), now.port.c_str(), static_cast<long>(now.connects));
  }
  if (now.last_error != previous_.last_error && !now.last_error.empty()) {
    ROS_WARN("p3dx_base_node: %s", now.last_error.c_str());
  }
  previous_ = now;
}

bool P3dxBaseNode::EnableMotors(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  driver_->EnableMotors(true);
  return true;
}

bool P3dxBaseNode::DisableMotors(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  driver_->EnableMotors(false);
  return true;
}

}  // namespace bayes_imitation
