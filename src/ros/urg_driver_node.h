#ifndef BAYES_IMITATION_SRC_ROS_URG_DRIVER_NODE_H_
#define BAYES_IMITATION_SRC_ROS_URG_DRIVER_NODE_H_

// urg_driver_node: the thin ROS side of the URG driver. The protocol,
// reconnects and error budget live in bayes_imitation_urg; this converts its
// scans and diagnostics to ROS messages.

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <memory>
#include <mutex>
#include <string>

#include "bayes_imitation/urg/urg_driver.h"

namespace bayes_imitation {

// Everything the node reads from the parameter server (urg_node's names).
struct UrgNodeOptions {
  urg::UrgDriverOptions driver;
  std::string frame_id = "laser";
  double diagnostics_period_s = 1.0;
};

// Reads ~serial_port, ~serial_baud, ~frame_id, ~angle_min, ~angle_max,
// ~cluster, ~skip, ~time_offset, ~error_limit, ~read_timeout,
// ~reconnect_max, ~diagnostics_period. Throws ParameterError naming what is
// invalid (ros/node_params.h).
UrgNodeOptions ReadUrgNodeOptions(const ros::NodeHandle& private_nh);

// urg_node-style diagnostics: OK "Streaming" when scans arrive at the
// expected rate without drops since `previous`, WARN on drops or a low rate,
// ERROR when not streaming. `expected_hz` is the configured scan rate.
diagnostic_msgs::DiagnosticStatus ToDiagnosticStatus(const urg::UrgDiagnostics& now,
                                                     const urg::UrgDiagnostics& previous,
                                                     double expected_hz);

// Owns the driver, publishes `scan` and `/diagnostics`.
class UrgDriverNode {
 public:
  UrgDriverNode(ros::NodeHandle nh, UrgNodeOptions options);
  ~UrgDriverNode();

  UrgDriverNode(const UrgDriverNode&) = delete;
  UrgDriverNode& operator=(const UrgDriverNode&) = delete;

 private:
  void PublishDiagnostics(const ros::WallTimerEvent& event);

  const UrgNodeOptions options_;
  ros::NodeHandle nh_;
  ros::Publisher scan_pub_;
  ros::Publisher diagnostics_pub_;
  ros::WallTimer diagnostics_timer_;
  urg::UrgDiagnostics previous_;
  std::unique_ptr<urg::UrgDriver> driver_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_URG_DRIVER_NODE_H_
