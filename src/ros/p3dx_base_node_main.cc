// p3dx_base_node: drives a Pioneer P3-DX over its ARCOS serial protocol with
// RosAria's topics: cmd_vel in; odom (+ tf), battery_voltage, motors_state,
// bumper_state, sonar and /diagnostics out; enable_motors / disable_motors.

#include <ros/package.h>
#include <ros/ros.h>

#include "bayes_imitation/ros/node_params.h"
#include "bayes_imitation/ros/node_usage.h"
#include "p3dx_base_node.h"

namespace {

constexpr char kUsage[] =
    "Usage: rosrun bayes_imitation p3dx_base_node [_port:=/dev/ttyUSB0] ...\n"
    "Pioneer base driver (ARCOS client protocol, no ARIA needed). Subscribes\n"
    "geometry_msgs/Twist on cmd_vel; publishes nav_msgs/Odometry on odom (frame odom,\n"
    "child base_link) and tf, std_msgs/Float64 battery_voltage, std_msgs/Bool\n"
    "motors_state, bayes_imitation/BumperState bumper_state, sensor_msgs/PointCloud\n"
    "sonar and /diagnostics; services ~enable_motors and ~disable_motors (std_srvs/Empty).\n"
    "Private parameters (RosAria's names where it has them):\n"
    "  port (/dev/ttyUSB0)  baud (9600: 9600, 19200, 38400, 57600, 115200)\n"
    "  cmd_vel_timeout (0.6 s: zero velocity when no cmd_vel came for this long)\n"
    "  robot_file (robots/p3dx_aria.yaml: limits and the ARCOS conversion factors)\n"
    "  odom_frame (odom)  base_frame (base_link)  publish_tf (true)\n"
    "  sip_timeout (1 s: no SIP for this long, reconnect)  reconnect_max (4 s)\n"
    "  diagnostics_period (1 s)\n";

std::string DefaultRobotFile() {
  const std::string package = ros::package::getPath("bayes_imitation");
  return package.empty() ? "" : package + "/robots/p3dx_aria.yaml";
}

}  // namespace

int main(int argc, char** argv) {
  if (bayes_imitation::PrintUsageIfAsked(argc, argv, kUsage)) return 0;
  ros::init(argc, argv, "p3dx_base_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  bayes_imitation::arcos::ArcosParams params;
  const auto read = bayes_imitation::ReadNodeOptions(
      "p3dx_base_node", [&] { return bayes_imitation::ReadP3dxNodeOptions(pnh, DefaultRobotFile(), &params); });
  if (!read) return bayes_imitation::kBadParameterExit;
  const bayes_imitation::P3dxNodeOptions& options = *read;
  const auto& d = options.driver;
  ROS_INFO(
      "p3dx_base_node: port %s, baud %d, cmd_vel_timeout %.2f, robot_file %s (max %.0f mm/s, "
      "%.0f deg/s), frames %s -> %s, publish_tf %s, sip_timeout %.2f, reconnect_max %.2f",
      d.port.c_str(), d.baud, d.command_timeout_s, options.robot_file.c_str(), d.max_vel_mm_s,
      d.max_rot_vel_deg_s, options.odom_frame.c_str(), options.base_frame.c_str(),
      options.publish_tf ? "true" : "false", d.sip_timeout_s, d.reconnect_max_s);
  bayes_imitation::P3dxBaseNode node(nh, options, params);
  // Two threads: cmd_vel is never queued behind a service call or the timer.
  ros::MultiThreadedSpinner spinner(2);
  spinner.spin();
  return 0;
}
