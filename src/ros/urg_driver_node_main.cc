// urg_driver_node: publishes a Hokuyo URG's scans on `scan` and its health on
// /diagnostics, reconnecting after timeouts and unplugs.

#include <ros/ros.h>

#include "bayes_imitation/ros/node_params.h"
#include "bayes_imitation/ros/node_usage.h"
#include "urg_driver_node.h"

namespace {

constexpr char kUsage[] =
    "Usage: rosrun bayes_imitation urg_driver_node [_serial_port:=/dev/ttyACM0] ...\n"
    "Hokuyo URG (SCIP 2.0) driver. Publishes sensor_msgs/LaserScan on scan and\n"
    "diagnostic_msgs/DiagnosticArray on /diagnostics.\n"
    "Private parameters (urg_node's names):\n"
    "  serial_port (/dev/ttyACM0)  serial_baud (115200: 19200, 38400, 57600, 115200)\n"
    "  frame_id (laser)  angle_min (-3.15 rad)  angle_max (3.15 rad), clamped to the\n"
    "  sensor  cluster (1)  skip (0)  time_offset (0 s)  error_limit (4 consecutive\n"
    "  bad scans before a reconnect)  read_timeout (1 s)  reconnect_max (4 s)\n"
    "  diagnostics_period (1 s)\n";

}  // namespace

int main(int argc, char** argv) {
  if (bayes_imitation::PrintUsageIfAsked(argc, argv, kUsage)) return 0;
  ros::init(argc, argv, "urg_driver_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  const auto read = bayes_imitation::ReadNodeOptions("urg_driver_node", [&] { return bayes_imitation::ReadUrgNodeOptions(pnh); });
  if (!read) return bayes_imitation::kBadParameterExit;
  const bayes_imitation::UrgNodeOptions& options = *read;
  const auto& d = options.driver;
  ROS_INFO(
      "urg_driver_node: serial_port %s, serial_baud %d, frame_id %s, angle_min %.4f, "
      "angle_max %.4f, cluster %d, skip %d, time_offset %.4f, error_limit %d, "
      "read_timeout %.2f, reconnect_max %.2f",
      d.serial_port.c_str(), d.serial_baud, options.frame_id.c_str(), d.angle_min_rad,
      d.angle_max_rad, d.cluster, d.skip, d.time_offset_s, d.error_limit, d.read_timeout_s,
      d.reconnect_max_s);
  bayes_imitation::UrgDriverNode node(nh, options);
  ros::spin();
  return 0;
}
