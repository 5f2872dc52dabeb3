#ifndef BAYES_IMITATION_SRC_ROS_P3DX_BASE_NODE_H_
#define BAYES_IMITATION_SRC_ROS_P3DX_BASE_NODE_H_

// p3dx_base_node: the thin ROS side of the ARCOS base driver, with RosAria's
// topics, services and parameters. Protocol, reconnects and the command
// watchdog live in bayes_imitation_arcos; this converts and forwards.

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>

#include "bayes_imitation/BumperState.h"
#include "bayes_imitation/arcos/arcos_driver.h"
#include "bayes_imitation/arcos/arcos_params.h"

namespace bayes_imitation {

// Everything the node reads from the parameter server.
struct P3dxNodeOptions {
  arcos::ArcosDriverOptions driver;
  std::string robot_file;  // limits and the arcos block
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  bool publish_tf = true;
  int front_bumpers = 5;  // bumpers per ring reported on bumper_state (p3dx-sh.p: 5 and 5)
  int rear_bumpers = 5;
  double diagnostics_period_s = 1.0;
};

// Reads ~port, ~baud, ~cmd_vel_timeout, ~robot_file, ~odom_frame,
// ~base_frame, ~publish_tf, ~sip_timeout, ~reconnect_max,
// ~diagnostics_period; the robot file's limits go to the driver.
// `default_robot_file` is used when ~robot_file is not set. Throws
// ParameterError (ros/node_params.h) naming the parameter or the file, line
// and key.
P3dxNodeOptions ReadP3dxNodeOptions(const ros::NodeHandle& private_nh,
                                    const std::string& default_robot_file, arcos::ArcosParams* params);

// OK while SIPs arrive without drops since `previous`, WARN on dropped
// packets or a stall, ERROR when not connected.
diagnostic_msgs::DiagnosticStatus ToDiagnosticStatus(const arcos::ArcosStatus& now,
                                                     const arcos::ArcosStatus& previous);

// Owns the driver; subscribes cmd_vel, publishes odom (+ tf), battery_voltage,
// motors_state, bumper_state, sonar and /diagnostics; serves enable_motors
// and disable_motors.
class P3dxBaseNode {
 public:
  P3dxBaseNode(ros::NodeHandle nh, P3dxNodeOptions options, arcos::ArcosParams params);
  ~P3dxBaseNode();
  P3dxBaseNode(const P3dxBaseNode&) = delete;
  P3dxBaseNode& operator=(const P3dxBaseNode&) = delete;

 private:
  void HandleCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  void PublishSip(const arcos::ArcosStatus& status);
  void PublishDiagnostics(const ros::WallTimerEvent& event);
  bool EnableMotors(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool DisableMotors(std_srvs::Empty::Request&, std_srvs::Empty::Response&);

  const P3dxNodeOptions options_;
  const arcos::ArcosParams params_;
  ros::NodeHandle nh_;
  ros::Publisher odom_pub_, battery_pub_, motors_pub_, bumper_pub_, sonar_pub_, diagnostics_pub_;
  ros::Subscriber cmd_vel_sub_;
  ros::ServiceServer enable_srv_, disable_srv_;
  ros::WallTimer diagnostics_timer_;
  tf2_ros::TransformBroadcaster tf_;
  arcos::ArcosStatus previous_;
  std::unique_ptr<arcos::ArcosDriver> driver_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_P3DX_BASE_NODE_H_
