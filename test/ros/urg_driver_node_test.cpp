// Message conversions of urg_driver_node (no master needed).

#include "urg_driver_node.h"

#include <gtest/gtest.h>

#include "bayes_imitation/ros/msg_conversion.h"

#include <cmath>

namespace bayes_imitation {
namespace {

urg::FullScan MakeScan() {
  urg::FullScan scan;
  scan.stamp_s = 1700000000.25;
  scan.angle_min_rad = -0.5;
  scan.angle_max_rad = 0.5;
  scan.angle_increment_rad = 0.5;
  scan.time_increment_s = 0.1 / 1024;
  scan.scan_time_s = 0.1;
  scan.range_min_m = 0.02;
  scan.range_max_m = 5.6;
  scan.ranges_mm = {1234, 19, 20, 0, 5600};
  return scan;
}

TEST(UrgDriverNodeTest, LaserScanInSiUnitsWithErrorCodesAsNan) {
  const sensor_msgs::LaserScan msg = LaserScanFromFullScan(MakeScan(), "laser");
  EXPECT_EQ(msg.header.frame_id, "laser");
  EXPECT_EQ(msg.header.stamp.sec, 1700000000u);
  EXPECT_NEAR(msg.header.stamp.nsec, 250000000u, 1000);
  EXPECT_FLOAT_EQ(msg.angle_min, -0.5f);
  EXPECT_FLOAT_EQ(msg.angle_max, 0.5f);
  EXPECT_FLOAT_EQ(msg.angle_increment, 0.5f);
  EXPECT_FLOAT_EQ(msg.scan_time, 0.1f);
  EXPECT_FLOAT_EQ(msg.range_min, 0.02f);
  EXPECT_FLOAT_EQ(msg.range_max, 5.6f);
  ASSERT_EQ(msg.ranges.size(), 5u);
  EXPECT_FLOAT_EQ(msg.ranges[0], 1.234f);
  EXPECT_TRUE(std::isnan(msg.ranges[1]));  // 19: error code
  EXPECT_FLOAT_EQ(msg.ranges[2], 0.02f);   // DMIN itself is a reading
  EXPECT_TRUE(std::isnan(msg.ranges[3]));  // 0: error code
  EXPECT_FLOAT_EQ(msg.ranges[4], 5.6f);
}

urg::UrgDiagnostics Streaming() {
  urg::UrgDiagnostics d;
  d.state = urg::UrgDriverState::kStreaming;
  d.port = "/dev/ttyACM0";
  d.version.serial = "H0614967";
  d.scans = 100;
  d.scan_rate_hz = 10.0;
  return d;
}

std::string Value(const diagnostic_msgs::DiagnosticStatus& status, const std::string& key) {
  for (const auto& kv : status.values) {
    if (kv.key == key) return kv.value;
  }
  return "<missing>";
}

TEST(UrgDriverNodeTest, DiagnosticsOkWhenStreaming) {
  const auto status = ToDiagnosticStatus(Streaming(), Streaming(), 10.0);
  EXPECT_EQ(status.level, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(status.message, "Streaming");
  EXPECT_EQ(status.hardware_id, "H0614967");
  EXPECT_EQ(Value(status, "Scans"), "100");
  EXPECT_EQ(Value(status, "Port"), "/dev/ttyACM0");
}

TEST(UrgDriverNodeTest, DiagnosticsWarnOnDropsSinceTheLastReport) {
  urg::UrgDiagnostics now = Streaming();
  now.dropped_checksum = 3;
  now.last_error = "checksum error: data line 4 has a bad checksum";
  urg::UrgDiagnostics before = Streaming();
  before.dropped_checksum = 1;
  const auto status = ToDiagnosticStatus(now, before, 10.0);
  EXPECT_EQ(status.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_NE(status.message.find("2 scan(s) dropped"), std::string::npos) << status.message;
  EXPECT_EQ(Value(status, "Dropped (checksum)"), "3");
  // No new drops: OK again.
  EXPECT_EQ(ToDiagnosticStatus(now, now, 10.0).level, diagnostic_msgs::DiagnosticStatus::OK);
}

TEST(UrgDriverNodeTest, DiagnosticsWarnOnALowRate) {
  urg::UrgDiagnostics now = Streaming();
  now.scan_rate_hz = 5.0;
  EXPECT_EQ(ToDiagnosticStatus(now, now, 10.0).level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_EQ(ToDiagnosticStatus(now, now, 5.0).level, diagnostic_msgs::DiagnosticStatus::OK);
}

TEST(UrgDriverNodeTest, DiagnosticsErrorWhenNotStreaming) {
  urg::UrgDiagnostics now = Streaming();
  now.state = urg::UrgDriverState::kWaitingToReconnect;
  now.last_error = "i/o error: /dev/ttyACM0: cannot open: No such file or directory";
  const auto status = ToDiagnosticStatus(now, now, 10.0);
  EXPECT_EQ(status.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  EXPECT_NE(status.message.find("waiting to reconnect"), std::string::npos) << status.message;
  EXPECT_NE(status.message.find("No such file"), std::string::npos) << status.message;
}

}  // namespace
}  // namespace bayes_imitation
