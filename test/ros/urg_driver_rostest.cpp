// Runs against urg_driver.test: the real node and the emulator. Checks the
// published scans (values of the emulator's room, hand-calculated) and that
// the node survives every fault injected through the emulator's FIFO.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "urg_driver_node.h"
#include "bayes_imitation/ros/node_params.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWaitS = 25.0;  // generous: loaded machine

// Collects what the node publishes.
class Listener {
 public:
  explicit Listener(ros::NodeHandle& nh)
      : scan_sub_(nh.subscribe("scan", 50, &Listener::OnScan, this)),
        diag_sub_(nh.subscribe("/diagnostics", 50, &Listener::OnDiagnostics, this)) {}

  int64_t scans() {
    std::lock_guard<std::mutex> lock(mutex_);
    return scans_;
  }
  sensor_msgs::LaserScan last_scan() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_scan_;
  }
  diagnostic_msgs::DiagnosticStatus last_status() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_status_;
  }
  // A numeric diagnostics value of the latest status (-1 if absent).
  double Value(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& kv : last_status_.values) {
      if (kv.key == key) return std::stod(kv.value);
    }
    return -1;
  }

 private:
  void OnScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_scan_ = *msg;
    ++scans_;
  }
  void OnDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& status : msg->status) {
      if (status.name == "urg_driver_node: Hokuyo URG") last_status_ = status;
    }
  }

  std::mutex mutex_;
  ros::Subscriber scan_sub_;
  ros::Subscriber diag_sub_;
  int64_t scans_ = 0;
  sensor_msgs::LaserScan last_scan_;
  diagnostic_msgs::DiagnosticStatus last_status_;
};

Listener* g_listener = nullptr;
std::string g_control;

bool WaitUntil(const std::function<bool()>& condition, double timeout_s = kWaitS) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline && ros::ok()) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return condition();
}

bool MoreScans(int64_t n) {
  const int64_t target = g_listener->scans() + n;
  return WaitUntil([&] { return g_listener->scans() >= target; });
}

bool Inject(const std::string& command) {
  const int fd = ::open(g_control.c_str(), O_WRONLY | O_NONBLOCK);
  if (fd < 0) return false;
  const std::string line = command + "\n";
  const bool ok = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  ::close(fd);
  return ok;
}

// The emulator's room at full resolution: reading j is step 44 + j.
void ExpectRoomScan(const sensor_msgs::LaserScan& scan) {
  EXPECT_EQ(scan.header.frame_id, "laser");
  ASSERT_EQ(scan.ranges.size(), 682u);  // steps 44..725
  EXPECT_NEAR(scan.angle_min, -119.53125 * kPi / 180, 1e-5);
  EXPECT_NEAR(scan.angle_max, (725 - 384) * 2 * kPi / 1024, 1e-5);
  EXPECT_NEAR(scan.angle_increment, 2 * kPi / 1024, 1e-7);
  EXPECT_NEAR(scan.scan_time, 0.1, 1e-6);
  EXPECT_NEAR(scan.range_min, 0.02, 1e-6);
  EXPECT_NEAR(scan.range_max, 5.6, 1e-6);
  EXPECT_NEAR(scan.ranges[384 - 44], 2.0, 1e-6);    // front wall
  EXPECT_NEAR(scan.ranges[640 - 44], 1.5, 1e-6);    // left wall at +90 deg
  EXPECT_NEAR(scan.ranges[128 - 44], 1.2, 1e-6);    // right wall at -90 deg
  EXPECT_NEAR(scan.ranges[512 - 44], 2.121, 1e-6);  // 1.5 m * sqrt(2) at +45 deg
  EXPECT_TRUE(std::isnan(scan.ranges[252 - 44]));   // error code 1 -> NaN
  EXPECT_GT(scan.header.stamp.toSec(), 1e9);
}

TEST(UrgDriverRostest, PublishesTheRoom) {
  ASSERT_TRUE(MoreScans(10)) << "no scans on " << ros::names::resolve("scan");
  ExpectRoomScan(g_listener->last_scan());
}

TEST(UrgDriverRostest, DiagnosticsSayStreaming) {
  ASSERT_TRUE(WaitUntil([] {
    const auto status = g_listener->last_status();
    return status.level == diagnostic_msgs::DiagnosticStatus::OK && status.message == "Streaming";
  })) << "last: " << g_listener->last_status().message;
  EXPECT_EQ(g_listener->last_status().hardware_id, "H0614967");
  EXPECT_GE(g_listener->Value("Scans"), 1);
}

TEST(UrgDriverRostest, SurvivesBadChecksums) {
  ASSERT_TRUE(Inject("bad_checksum 2"));
  ASSERT_TRUE(WaitUntil([] { return g_listener->Value("Dropped (checksum)") >= 2; }));
  ASSERT_TRUE(MoreScans(5));
  ExpectRoomScan(g_listener->last_scan());
}

TEST(UrgDriverRostest, SurvivesTruncatedLinesAndGarbage) {
  const double before = g_listener->Value("Dropped (checksum)") + g_listener->Value("Dropped (malformed)");
  ASSERT_TRUE(Inject("truncate 1"));
  ASSERT_TRUE(Inject("garbage 2"));
  ASSERT_TRUE(WaitUntil([&] {
    return g_listener->Value("Dropped (checksum)") + g_listener->Value("Dropped (malformed)") >=
           before + 2;
  }));
  ASSERT_TRUE(MoreScans(5));
  ExpectRoomScan(g_listener->last_scan());
}

TEST(UrgDriverRostest, SurvivesSilence) {
  ASSERT_TRUE(Inject("silence 2"));
  ASSERT_TRUE(WaitUntil([] { return g_listener->Value("Timeouts") >= 1; }));
  ASSERT_TRUE(WaitUntil([] { return g_listener->Value("Connects") >= 2; }));
  ASSERT_TRUE(MoreScans(5));
  ExpectRoomScan(g_listener->last_scan());
}

TEST(UrgDriverRostest, SurvivesUnplugAndReplug) {
  const double connects = g_listener->Value("Connects");
  ASSERT_TRUE(Inject("disconnect 1.5"));
  ASSERT_TRUE(WaitUntil([] { return g_listener->Value("I/O Errors") >= 1; }));
  ASSERT_TRUE(WaitUntil([&] { return g_listener->Value("Connects") >= connects + 1; }));
  ASSERT_TRUE(MoreScans(5));
  ExpectRoomScan(g_listener->last_scan());
  ASSERT_TRUE(WaitUntil([] { return g_listener->last_status().message == "Streaming"; }));
}

TEST(UrgNodeOptionsTest, ReadsUrgNodeParameterNames) {
  ros::NodeHandle pnh("/urg_options_test");
  pnh.setParam("serial_port", std::string("/dev/ttyACM3"));
  pnh.setParam("serial_baud", 38400);
  pnh.setParam("frame_id", std::string("front_laser"));
  pnh.setParam("angle_min", -1);  // an integer is fine for a number
  pnh.setParam("angle_max", 1.5);
  pnh.setParam("cluster", 3);
  pnh.setParam("skip", 1);
  pnh.setParam("time_offset", -0.02);
  pnh.setParam("error_limit", 7);
  bayes_imitation::UrgNodeOptions options;
  ASSERT_NO_THROW(options = bayes_imitation::ReadUrgNodeOptions(pnh));
  EXPECT_EQ(options.driver.serial_port, "/dev/ttyACM3");
  EXPECT_EQ(options.driver.serial_baud, 38400);
  EXPECT_EQ(options.frame_id, "front_laser");
  EXPECT_DOUBLE_EQ(options.driver.angle_min_rad, -1.0);
  EXPECT_DOUBLE_EQ(options.driver.angle_max_rad, 1.5);
  EXPECT_EQ(options.driver.cluster, 3);
  EXPECT_EQ(options.driver.skip, 1);
  EXPECT_DOUBLE_EQ(options.driver.time_offset_s, -0.02);
  EXPECT_EQ(options.driver.error_limit, 7);
}

TEST(UrgNodeOptionsTest, WrongTypeOrRangeIsNamed) {
  ros::NodeHandle pnh("/urg_options_bad");
  pnh.setParam("serial_baud", std::string("fast"));
  // The one parameter reader of every node (ros/node_params.h) names it.
  const auto error_of = [&pnh]() -> std::string {
    try {
      bayes_imitation::ReadUrgNodeOptions(pnh);
    } catch (const bayes_imitation::ParameterError& e) {
      return e.what();
    }
    return "";
  };
  std::string error = error_of();
  EXPECT_NE(error.find("parameter /urg_options_bad/serial_baud: expected an integer"), std::string::npos)
      << error;
  pnh.setParam("serial_baud", 115200);
  pnh.setParam("skip", 10);
  error = error_of();
  EXPECT_NE(error.find("skip must be in 0..9"), std::string::npos) << error;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "urg_driver_rostest");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  pnh.param<std::string>("control_fifo", g_control, "/tmp/bayes_imitation_urg_rostest_control");
  Listener listener(nh);
  g_listener = &listener;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  g_listener = nullptr;
  return result;
}
