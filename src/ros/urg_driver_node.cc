#include "urg_driver_node.h"

#include "bayes_imitation/ros/msg_conversion.h"
#include "bayes_imitation/ros/node_params.h"

#include <diagnostic_msgs/DiagnosticArray.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace bayes_imitation {

UrgNodeOptions ReadUrgNodeOptions(const ros::NodeHandle& pnh) {
  const ParamReader p(pnh);
  UrgNodeOptions o;
  urg::UrgDriverOptions& d = o.driver;
  d.serial_port = p.String("serial_port", d.serial_port);
  d.serial_baud = p.Int("serial_baud", d.serial_baud);
  o.frame_id = p.String("frame_id", o.frame_id);
  d.angle_min_rad = p.Number("angle_min", d.angle_min_rad);
  d.angle_max_rad = p.Number("angle_max", d.angle_max_rad);
  d.cluster = p.Int("cluster", d.cluster);
  d.skip = p.Int("skip", d.skip);
  d.time_offset_s = p.Number("time_offset", d.time_offset_s);
  d.error_limit = p.Int("error_limit", d.error_limit);
  d.read_timeout_s = p.Number("read_timeout", d.read_timeout_s);
  d.reconnect_max_s = p.Number("reconnect_max", d.reconnect_max_s);
  o.diagnostics_period_s = p.Number("diagnostics_period", o.diagnostics_period_s, NumberRange::kPositive);
  if (o.frame_id.empty()) p.Fail("frame_id", "is empty");
  d.reconnect_max_s = std::max(d.reconnect_max_s, d.reconnect_initial_s);
  // The driver's own rules (baud rates, cluster, skip, ...) name the parameter.
  const std::string error = urg::ValidateOptions(d);
  if (!error.empty()) throw ParameterError(pnh.getNamespace() + ": " + error);
  return o;
}

diagnostic_msgs::DiagnosticStatus ToDiagnosticStatus(const urg::UrgDiagnostics& now,
                                                     const urg::UrgDiagnostics& previous,
                                                     double expected_hz) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "urg_driver_node: Hokuyo URG";
  status.hardware_id = now.version.serial.empty() ? now.port : now.version.serial;
  const int64_t dropped = (now.dropped_checksum + now.dropped_malformed + now.device_errors) -
                          (previous.dropped_checksum + previous.dropped_malformed +
                           previous.device_errors);
  if (now.state != urg::UrgDriverState::kStreaming) {
    status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    status.message = std::string("Not streaming: ") + urg::ToString(now.state) +
                     (now.last_error.empty() ? "" : " (" + now.last_error + ")");
  } else if (dropped > 0) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = "Streaming, " + std::to_string(dropped) + " scan(s) dropped: " + now.last_error;
  } else if (now.scan_rate_hz > 0 && now.scan_rate_hz < 0.8 * expected_hz) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    std::ostringstream text;
    text << "Streaming below the expected rate (" << now.scan_rate_hz << " of " << expected_hz
         << " Hz)";
    status.message = text.str();
  } else {
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.message = "Streaming";
  }
  status.values = {
      DiagnosticEntry("Port", now.port),
      DiagnosticEntry("State", urg::ToString(now.state)),
      DiagnosticEntry("Vendor Name", now.version.vendor),
      DiagnosticEntry("Product Name", now.version.product),
      DiagnosticEntry("Firmware Version", now.version.firmware),
      DiagnosticEntry("Protocol", now.version.protocol),
      DiagnosticEntry("Hardware ID", now.version.serial),
      DiagnosticEntry("Model", now.parameters.model),
      DiagnosticEntry("Switched from SCIP 1.1", now.switched_from_scip1 ? "true" : "false"),
      DiagnosticEntry("Scan Rate (Hz)", now.scan_rate_hz),
      DiagnosticEntry("Expected Scan Rate (Hz)", expected_hz),
      DiagnosticEntry("Scans", now.scans),
      DiagnosticEntry("Dropped (checksum)", now.dropped_checksum),
      DiagnosticEntry("Dropped (malformed)", now.dropped_malformed),
      DiagnosticEntry("Device Errors", now.device_errors),
      DiagnosticEntry("Timeouts", now.timeouts),
      DiagnosticEntry("I/O Errors", now.io_errors),
      DiagnosticEntry("Connects", now.connects),
      DiagnosticEntry("Connect Failures", now.connect_failures),
      DiagnosticEntry("Consecutive Errors", now.consecutive_errors),
      DiagnosticEntry("Seconds Since Last Scan", now.seconds_since_last_scan),
      DiagnosticEntry("Last Error", now.last_error),
  };
  return status;
}

UrgDriverNode::UrgDriverNode(ros::NodeHandle nh, UrgNodeOptions options)
    : options_(std::move(options)), nh_(nh) {
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10);
  diagnostics_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  const std::string frame_id = options_.frame_id;
  ros::Publisher scan_pub = scan_pub_;
  driver_ = std::make_unique<urg::UrgDriver>(
      options_.driver,
      [scan_pub, frame_id](const urg::FullScan& scan) {
        scan_pub.publish(LaserScanFromFullScan(scan, frame_id));  // Publisher::publish is thread-safe
      });
  driver_->Start();
  diagnostics_timer_ = nh_.createWallTimer(ros::WallDuration(options_.diagnostics_period_s),
                                           &UrgDriverNode::PublishDiagnostics, this);
}

UrgDriverNode::~UrgDriverNode() {
  diagnostics_timer_.stop();
  driver_->Stop();
}

void UrgDriverNode::PublishDiagnostics(const ros::WallTimerEvent&) {
  const urg::UrgDiagnostics now = driver_->Diagnostics();
  // 600 rpm and every (skip + 1)-th scan; before PP arrives assume a URG-04LX.
  const double rpm = now.parameters.scan_rpm > 0 ? now.parameters.scan_rpm : 600.0;
  const double expected_hz = rpm / 60.0 / (options_.driver.skip + 1);
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  array.status.push_back(ToDiagnosticStatus(now, previous_, expected_hz));
  diagnostics_pub_.publish(array);
  if (now.connects != previous_.connects && now.connects > 1) {
    ROS_WARN("urg_driver_node: reconnected to %s (connection %ld)", now.port.c_str(),
             static_cast<long>(now.connects));
  }
  if (now.last_error != previous_.last_error && !now.last_error.empty()) {
    ROS_WARN("urg_driver_node: %s", now.last_error.c_str());
  }
  previous_ = now;
}

}  // namespace bayes_imitation
