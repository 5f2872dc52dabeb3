// p3dx_base_node (launched by base.launch) against a P3-DX emulated in this
// test process: odom follows the emulated robot's odometry, the motors stop
// within cmd_vel_timeout after cmd_vel stops, the motor services work, the
// sonar cloud lies on the box's walls, and the node reconnects after an
// unplug. Prints the command latency (cmd_vel published -> VEL packet at the
// robot, p50 / p99) and the reconnect time; nothing asserts speed.

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <std_srvs/Empty.h>
#include <tf2/utils.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "bayes_imitation/BumperState.h"
#include "bayes_imitation/arcos/arcos_emulator.h"
#include "bayes_imitation/arcos/robot_world.h"
#include "bayes_imitation/sim/world.h"
#include "rostest_main.h"

namespace bayes_imitation {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;

bool WaitFor(const std::function<bool()>& condition, double timeout_s = 30.0) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < deadline && ros::ok()) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

// A subscription with a lambda (roscpp's overloads cannot tell lambdas apart).
template <typename M>
ros::Subscriber Subscribe(ros::NodeHandle& nh, const std::string& topic, int queue,
                          std::function<void(const typename M::ConstPtr&)> callback) {
  return nh.subscribe<M>(topic, static_cast<uint32_t>(queue),
                         boost::function<void(const typename M::ConstPtr&)>(callback));
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

// The emulated robot and what the test saw on the node's topics.
class P3dxBaseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle pnh("~");
    std::string tty, world_file;
    ASSERT_TRUE(pnh.getParam("tty", tty));
    ASSERT_TRUE(pnh.getParam("world", world_file));
    pnh.param("cmd_vel_timeout", cmd_vel_timeout_, 0.6);
    const sim::WorldSpec spec = sim::LoadWorld(world_file);
    arcos::ArcosEmulatorOptions o;
    o.link_path = tty;
    o.robot = spec.robot;
    o.params = arcos::LoadArcosParams(spec.robot.file);
    o.on_command = [](const arcos::Command& c) {
      if (c.number != arcos::cmd::kVel) return;
      std::lock_guard<std::mutex> lock(mutex_);
      vel_arrivals_.emplace(c.value, Clock::now());
    };
    o.on_device = [](const std::string&) { replugged_at_ = Clock::now(); };
    world_ = new arcos::RobotWorld(spec, "", o.params.sonars);
    world_->Start();
    emulator_ = new arcos::ArcosEmulator(o, world_);
    std::string error;
    ASSERT_TRUE(emulator_->Start(&error)) << error;

    ros::NodeHandle nh;
    odom_sub_ = new ros::Subscriber(Subscribe<nav_msgs::Odometry>(nh, 
        "odom", 20, [](const nav_msgs::Odometry::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          odom_ = *m;
          ++odom_count_;
          last_odom_at_ = Clock::now();
        }));
    motors_sub_ = new ros::Subscriber(Subscribe<std_msgs::Bool>(nh, 
        "motors_state", 5, [](const std_msgs::Bool::ConstPtr& m) { motors_ = m->data; }));
    battery_sub_ = new ros::Subscriber(Subscribe<std_msgs::Float64>(nh, 
        "battery_voltage", 5, [](const std_msgs::Float64::ConstPtr& m) { battery_ = m->data; }));
    sonar_sub_ = new ros::Subscriber(Subscribe<sensor_msgs::PointCloud>(nh, 
        "sonar", 5, [](const sensor_msgs::PointCloud::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          sonar_ = *m;
        }));
    bumper_sub_ = new ros::Subscriber(Subscribe<BumperState>(nh, 
        "bumper_state", 5, [](const BumperState::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          bumper_ = *m;
          ++bumper_count_;
        }));
    cmd_pub_ = new ros::Publisher(nh.advertise<geometry_msgs::Twist>("cmd_vel", 10));
    spinner_ = new ros::AsyncSpinner(2);
    spinner_->start();
    ASSERT_TRUE(WaitFor([] { return odom_count_ > 5 && motors_.load(); }, 60))
        << "no odom from p3dx_base_node";
    ASSERT_TRUE(WaitFor([] { return cmd_pub_->getNumSubscribers() > 0; }, 10));
  }

  static void TearDownTestSuite() {
    spinner_->stop();
    emulator_->Stop();
    world_->Stop();
  }

  static void Publish(double v_m_s, double w_rad_s) {
    geometry_msgs::Twist t;
    t.linear.x = v_m_s;
    t.angular.z = w_rad_s;
    cmd_pub_->publish(t);
  }

  static nav_msgs::Odometry Odom() {
    std::lock_guard<std::mutex> lock(mutex_);
    return odom_;
  }

  static double cmd_vel_timeout_;
  static arcos::RobotWorld* world_;
  static arcos::ArcosEmulator* emulator_;
  static ros::Subscriber *odom_sub_, *motors_sub_, *battery_sub_, *sonar_sub_, *bumper_sub_;
  static ros::Publisher* cmd_pub_;
  static ros::AsyncSpinner* spinner_;
  static std::mutex mutex_;
  static nav_msgs::Odometry odom_;
  static int64_t odom_count_;
  static Clock::time_point last_odom_at_, replugged_at_;
  static std::atomic<bool> motors_;
  static std::atomic<double> battery_;
  static sensor_msgs::PointCloud sonar_;
  static BumperState bumper_;
  static int64_t bumper_count_;
  static std::multimap<int, Clock::time_point> vel_arrivals_;
};

double P3dxBaseTest::cmd_vel_timeout_ = 0.6;
arcos::RobotWorld* P3dxBaseTest::world_ = nullptr;
arcos::ArcosEmulator* P3dxBaseTest::emulator_ = nullptr;
ros::Subscriber *P3dxBaseTest::odom_sub_, *P3dxBaseTest::motors_sub_, *P3dxBaseTest::battery_sub_,
    *P3dxBaseTest::sonar_sub_, *P3dxBaseTest::bumper_sub_;
ros::Publisher* P3dxBaseTest::cmd_pub_ = nullptr;
ros::AsyncSpinner* P3dxBaseTest::spinner_ = nullptr;
std::mutex P3dxBaseTest::mutex_;
nav_msgs::Odometry P3dxBaseTest::odom_;
int64_t P3dxBaseTest::odom_count_ = 0;
Clock::time_point P3dxBaseTest::last_odom_at_, P3dxBaseTest::replugged_at_;
std::atomic<bool> P3dxBaseTest::motors_{false};
std::atomic<double> P3dxBaseTest::battery_{0.0};
sensor_msgs::PointCloud P3dxBaseTest::sonar_;
BumperState P3dxBaseTest::bumper_;
int64_t P3dxBaseTest::bumper_count_ = 0;
std::multimap<int, Clock::time_point> P3dxBaseTest::vel_arrivals_;

TEST_F(P3dxBaseTest, A_StatusTopics) {
  EXPECT_NEAR(battery_.load(), 12.5, 1e-6);
  ASSERT_TRUE(WaitFor([] {
    std::lock_guard<std::mutex> lock(mutex_);
    return sonar_.points.size() == 16 && bumper_count_ > 0;
  }));
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(odom_.header.frame_id, "odom");
  EXPECT_EQ(odom_.child_frame_id, "base_link");
  EXPECT_EQ(bumper_.front_bumpers.size(), 5u);
  EXPECT_EQ(bumper_.rear_bumpers.size(), 5u);
  // The robot stands at the centre of the 4 x 3 m box facing +x: every echo
  // lies on a wall, 2.0 m ahead or behind (|x|) or 1.5 m to a side (|y|).
  EXPECT_EQ(sonar_.header.frame_id, "base_link");
  for (const auto& p : sonar_.points) {
    const double to_wall = std::min(std::abs(std::abs(p.x) - 2.0), std::abs(std::abs(p.y) - 1.5));
    EXPECT_LT(to_wall, 0.01) << "sonar point " << p.x << ", " << p.y;
  }
}

TEST_F(P3dxBaseTest, B_OdomFollowsTheEmulatedRobot) {
  // 0.3 m/s and 0.3 rad/s for 2 s at 10 Hz, then zero.
  for (int i = 0; i < 20; ++i) {
    Publish(0.3, 0.3);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_GT(std::abs(Odom().twist.twist.linear.x), 0.1);
  Publish(0.0, 0.0);
  ASSERT_TRUE(WaitFor([] {
    const arcos::BaseState b = world_->State();
    return b.vel_mm_s == 0.0 && b.rot_vel_deg_s == 0.0;
  }, 10));
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // SIPs after the stop
  const arcos::BaseState b = world_->State();
  const nav_msgs::Odometry o = Odom();
  EXPECT_GT(std::hypot(b.odometry.x_mm, b.odometry.y_mm), 200.0);  // it did drive
  EXPECT_NEAR(o.pose.pose.position.x * 1000.0, b.odometry.x_mm, 3.0);
  EXPECT_NEAR(o.pose.pose.position.y * 1000.0, b.odometry.y_mm, 3.0);
  EXPECT_NEAR(tf2::getYaw(o.pose.pose.orientation) * 180.0 / kPi, b.odometry.theta_deg, 0.3);
  EXPECT_NEAR(o.twist.twist.linear.x, 0.0, 1e-3);
}

TEST_F(P3dxBaseTest, C_MotorsStopWithinCmdVelTimeout) {
  for (int i = 0; i < 10; ++i) {
    Publish(0.25, 0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(WaitFor([] { return emulator_->Counters().commanded_vel_mm_s == 250.0; }, 5));
  Publish(0.25, 0.0);
  const auto last = Clock::now();  // then silence on cmd_vel
  ASSERT_TRUE(WaitFor([] { return emulator_->Counters().commanded_vel_mm_s == 0.0; }, 5));
  const double stopped_after = std::chrono::duration<double>(Clock::now() - last).count();
  std::printf("p3dx_base_rostest: motors commanded zero %.3f s after the last cmd_vel "
              "(cmd_vel_timeout %.2f s)\n", stopped_after, cmd_vel_timeout_);
  EXPECT_GT(stopped_after, cmd_vel_timeout_ - 0.1);  // not before the timeout
  EXPECT_LT(stopped_after, cmd_vel_timeout_ + 0.3);  // and within it (plus one transport hop)
  ASSERT_TRUE(WaitFor([] { return world_->State().vel_mm_s == 0.0; }, 5));
}

TEST_F(P3dxBaseTest, D_MotorServices) {
  ros::NodeHandle nh;
  std_srvs::Empty call;
  ASSERT_TRUE(ros::service::waitForService("/p3dx_base_node/disable_motors", 10000));
  ASSERT_TRUE(ros::service::call("/p3dx_base_node/disable_motors", call));
  ASSERT_TRUE(WaitFor([] { return !motors_.load(); }, 5));
  EXPECT_FALSE(emulator_->Counters().motors_enabled);
  ASSERT_TRUE(ros::service::call("/p3dx_base_node/enable_motors", call));
  ASSERT_TRUE(WaitFor([] { return motors_.load(); }, 5));
  EXPECT_TRUE(emulator_->Counters().motors_enabled);
}

TEST_F(P3dxBaseTest, E_CommandLatency) {
  // Distinct speeds 20 times a second; each VEL's arrival at the robot
  // against its publication. Speeds go up and down (0..200 mm/s) so the
  // robot stays in the box.
  std::vector<double> latencies_ms;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    vel_arrivals_.clear();
  }
  for (int i = 0; i < 200 && ros::ok(); ++i) {
    const int mm_s = (i % 2 == 0) ? 101 + i / 2 % 50 : -(101 + i / 2 % 50);
    const auto sent = Clock::now();
    Publish(mm_s / 1000.0, 0.0);
    const bool arrived = WaitFor([&] {
      std::lock_guard<std::mutex> lock(mutex_);
      auto range = vel_arrivals_.equal_range(mm_s);
      for (auto it = range.first; it != range.second; ++it) {
        if (it->second >= sent) {
          latencies_ms.push_back(std::chrono::duration<double, std::milli>(it->second - sent).count());
          vel_arrivals_.erase(it);
          return true;
        }
      }
      return false;
    }, 2.0);
    EXPECT_TRUE(arrived) << "VEL " << mm_s << " never reached the robot";
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  Publish(0.0, 0.0);
  ASSERT_GE(latencies_ms.size(), 150u);
  std::printf("p3dx_base_rostest: command latency cmd_vel -> VEL at the robot over %zu commands: "
              "p50 %.2f ms, p99 %.2f ms, max %.2f ms\n", latencies_ms.size(),
              Percentile(latencies_ms, 0.5), Percentile(latencies_ms, 0.99),
              *std::max_element(latencies_ms.begin(), latencies_ms.end()));
  std::fflush(stdout);
}

TEST_F(P3dxBaseTest, F_ReconnectsAfterAnUnplug) {
  std::string message;
  ASSERT_TRUE(emulator_->ApplyControlCommand("disconnect 1.0", &message));
  const auto unplugged = Clock::now();
  ASSERT_TRUE(WaitFor([] { return emulator_->Counters().devices >= 2; }, 10));
  const auto replug = replugged_at_;
  ASSERT_TRUE(WaitFor([&] {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_odom_at_ > replug + std::chrono::milliseconds(1);
  }, 20)) << "no odom after the replug";
  const double from_replug = std::chrono::duration<double>(last_odom_at_ - replug).count();
  const double from_unplug = std::chrono::duration<double>(last_odom_at_ - unplugged).count();
  std::printf("p3dx_base_rostest: reconnect: first odom %.3f s after the replug "
              "(%.3f s after the 1.0 s unplug began)\n", from_replug, from_unplug);
  std::fflush(stdout);
  ASSERT_TRUE(WaitFor([] { return motors_.load(); }, 5));
  EXPECT_EQ(emulator_->Counters().opens, 2);
  // Odometry goes on from where it was (the robot stood still meanwhile).
  const arcos::BaseState b = world_->State();
  const nav_msgs::Odometry o = Odom();
  EXPECT_NEAR(o.pose.pose.position.x * 1000.0, b.odometry.x_mm, 5.0);
  EXPECT_NEAR(o.pose.pose.position.y * 1000.0, b.odometry.y_mm, 5.0);
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  return bayes_imitation::testing::RunRostest(argc, argv, "p3dx_base_rostest", 0);
}
