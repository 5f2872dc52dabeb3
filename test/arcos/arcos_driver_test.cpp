// The base driver against the emulated P3-DX over a pseudo-terminal:
// handshake, velocities, odometry across the counter wrap, bad and cut
// packets, garbage, silence, unplug and replug.

#include <gtest/gtest.h>

#include <cmath>

#include "arcos_test_util.h"
#include "bayes_imitation/arcos/arcos_driver.h"
#include "bayes_imitation/serial/serial_port.h"

namespace bayes_imitation {
namespace arcos {
namespace {

using Clock = std::chrono::steady_clock;

ArcosDriverOptions Options(const EmulatedRobot& robot) {
  ArcosDriverOptions o = WithRobotLimits(ArcosDriverOptions{}, robot.options().robot);
  o.port = robot.link();
  return o;
}

double Distance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x_mm - b.x_mm, a.y_mm - b.y_mm);
}

TEST(ArcosDriver, HandshakeIdentityAndMotorsEnabled) {
  EmulatedRobot robot;
  ArcosDriver driver(Options(robot), robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().sips >= 3; }));
  const ArcosStatus s = driver.Status();
  EXPECT_EQ(s.state, ArcosDriverState::kConnected);
  EXPECT_EQ(s.identity.name, "bayes_imitation");
  EXPECT_EQ(s.identity.robot_class, "Pioneer");
  EXPECT_EQ(s.identity.subclass, "p3dx-sh");
  EXPECT_EQ(s.connects, 1);
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().motors_enabled; }));
  EXPECT_NEAR(driver.Status().battery_v, 12.5, 1e-9);
  EXPECT_EQ(driver.Status().sonar_mm.size(), 16u);
  // The limits of robots/p3dx.yaml went out with SETV / SETRV / SETA / SETRA.
  const ArcosEmulatorCounters c = robot.emulator().Counters();
  EXPECT_DOUBLE_EQ(c.max_vel_mm_s, 1000);
  EXPECT_DOUBLE_EQ(c.max_rot_deg_s, 100);
  EXPECT_DOUBLE_EQ(c.trans_accel_mm_s2, 300);
  EXPECT_DOUBLE_EQ(c.trans_decel_mm_s2, 600);
  EXPECT_DOUBLE_EQ(c.rot_accel_deg_s2, 100);
  driver.Stop();
  // Stop sends CLOSE: the robot is closed for the next client.
  ASSERT_TRUE(WaitUntil([&] { return !robot.emulator().Counters().open; }, 5));
}

TEST(ArcosDriver, VelocitiesAndOdometryFollowTheRobot) {
  EmulatedRobot robot;
  ArcosDriver driver(Options(robot), robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().motors_enabled; }));
  const Pose2D start = robot.world().State().true_pose;
  // PolicyLoop-style: a command every 100 ms.
  ASSERT_TRUE(WaitUntil([&] {
    driver.SetVelocities(250, 0);
    return std::abs(driver.GetVel() - 250) < 1.0;
  }));
  EXPECT_NEAR(driver.GetRotVel(), 0.0, 0.2);
  ASSERT_TRUE(WaitUntil([&] {
    driver.SetVelocities(250, 0);
    return Distance(robot.world().State().true_pose, start) > 400;
  }));
  ASSERT_TRUE(WaitUntil([&] {
    driver.SetVelocities(0, 0);
    return robot.world().State().vel_mm_s == 0.0;
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a SIP after the stop
  // The driver's odometry is the robot's (started at zero, facing +x).
  const BaseState b = robot.world().State();
  const Pose2D odo = driver.GetPose();
  EXPECT_NEAR(odo.x_mm, b.odometry.x_mm, 2.0);
  EXPECT_NEAR(odo.y_mm, b.odometry.y_mm, 2.0);
  EXPECT_NEAR(odo.theta_deg, b.odometry.theta_deg, 0.2);
  // Turning: 40 deg/s counter-clockwise.
  ASSERT_TRUE(WaitUntil([&] {
    driver.SetVelocities(0, 40);
    return std::abs(driver.GetRotVel() - 40) < 0.5;
  }));
  EXPECT_NEAR(driver.GetVel(), 0.0, 1.0);
  driver.SetVelocities(0, 0);
}

TEST(ArcosDriver, OdometryContinuousAcrossTheCounterWrap) {
  // The counters start 100 mm and 10 units short of their wrap.
  EmulatedRobot robot([](ArcosEmulatorOptions* o) {
    o->boot_x = 32668;
    o->boot_th = 4086;
  });
  ArcosDriver driver(Options(robot), robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().motors_enabled; }));
  double largest_step = 0.0;
  Pose2D last = driver.GetPose();
  ASSERT_TRUE(WaitUntil([&] {
    driver.SetVelocities(300, 20);
    const Pose2D p = driver.GetPose();
    largest_step = std::max(largest_step, Distance(p, last));
    last = p;
    return robot.world().State().odometry.x_mm > 300;
  }));
  driver.SetVelocities(0, 0);
  ASSERT_TRUE(WaitUntil([&] { return robot.world().State().vel_mm_s == 0.0; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const BaseState b = robot.world().State();
  const Pose2D odo = driver.GetPose();
  EXPECT_NEAR(odo.x_mm, b.odometry.x_mm, 3.0);
  EXPECT_NEAR(odo.y_mm, b.odometry.y_mm, 3.0);
  EXPECT_NEAR(odo.theta_deg, b.odometry.theta_deg, 0.3);
  EXPECT_LT(largest_step, 100.0);  // no jump of 32768 mm at the wrap
}

TEST(ArcosDriver, BadChecksumsTruncatedPacketsAndGarbageAreDropped) {
  EmulatedRobot robot;
  ArcosDriver driver(Options(robot), robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().sips >= 3; }));
  std::string message;
  ASSERT_TRUE(robot.emulator().ApplyControlCommand("bad_checksum 5", &message));
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().bad_checksum >= 5; }));
  // Good SIPs in between: ten bad ones in a row are a second without a SIP,
  // which is sip_timeout (a reconnect; tested below).
  int64_t before = driver.Status().sips;
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().sips >= before + 3; }));
  ASSERT_TRUE(robot.emulator().ApplyControlCommand("truncate 5", &message));
  ASSERT_TRUE(WaitUntil([&] {
    const ArcosStatus s = driver.Status();
    return s.bad_checksum + s.truncated >= 10;
  }));
  before = driver.Status().sips;
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().sips >= before + 3; }));
  ASSERT_TRUE(robot.emulator().ApplyControlCommand("garbage 40", &message));
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().skipped_bytes >= 30; }));
  const int64_t sips = driver.Status().sips;
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().sips >= sips + 5; }));
  const ArcosStatus s = driver.Status();
  EXPECT_EQ(s.connects, 1);  // a bad packet is dropped, the link stays
  EXPECT_EQ(s.malformed, 0);
  EXPECT_EQ(s.state, ArcosDriverState::kConnected);
}

TEST(ArcosDriver, UnplugReconnectsAndNoStaleCommandReachesTheMotors) {
  EmulatedRobot robot;
  ArcosDriverOptions options = Options(robot);
  options.command_timeout_s = 30.0;  // only the reconnect rule may stop the old command
  ArcosDriver driver(options, robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().motors_enabled; }));
  driver.SetVelocities(200, 0);  // once, before the unplug
  ASSERT_TRUE(WaitUntil([&] { return robot.emulator().Counters().target_vel_mm_s > 150; }));
  std::string message;
  ASSERT_TRUE(robot.emulator().ApplyControlCommand("disconnect 2.5", &message));
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().state != ArcosDriverState::kConnected; }));
  // The robot, still open, stops on its own watchdog while nobody talks to it.
  ASSERT_TRUE(WaitUntil([&] { return robot.emulator().Counters().watchdog_stops >= 1; }));
  // Reconnected: a SIP came on the second connection.
  ASSERT_TRUE(WaitUntil([&] {
    const ArcosStatus st = driver.Status();
    return st.connects == 2 && st.last_reconnect_s > 0;
  }));
  const ArcosStatus s = driver.Status();
  EXPECT_GE(s.already_open, 1);  // it answered SYNC0 with SIPs: closed, synced again
  EXPECT_GE(s.io_errors + s.timeouts, 1);
  EXPECT_GT(s.last_reconnect_s, 2.0);
  ASSERT_TRUE(WaitUntil([&] { return robot.emulator().Counters().opens == 2; }));
  ASSERT_TRUE(WaitUntil([&] { return robot.emulator().Counters().motors_enabled; }));  // enabled again
  // For two seconds after the reconnect the motors aim at zero: the command
  // given before the unplug never comes back.
  const auto until = Clock::now() + std::chrono::seconds(2);
  while (Clock::now() < until) {
    ASSERT_EQ(robot.emulator().Counters().target_vel_mm_s, 0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // A new command drives again.
  ASSERT_TRUE(WaitUntil([&] {
    driver.SetVelocities(150, 0);
    return robot.emulator().Counters().target_vel_mm_s > 100;
  }));
  driver.SetVelocities(0, 0);
}

TEST(ArcosDriver, SilenceTimesOutAndReconnects) {
  EmulatedRobot robot;
  ArcosDriver driver(Options(robot), robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().sips >= 3; }));
  std::string message;
  ASSERT_TRUE(robot.emulator().ApplyControlCommand("silence 2", &message));
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().timeouts >= 1; }));
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().connects >= 2; }));
  const int64_t sips = driver.Status().sips;
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().sips > sips + 3; }));
}

TEST(ArcosDriver, WatchdogCommandsZero) {
  EmulatedRobot robot;
  ArcosDriverOptions options = Options(robot);
  options.command_timeout_s = 0.4;
  ArcosDriver driver(options, robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().motors_enabled; }));
  driver.SetVelocities(300, 10);
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().commanded_vel_mm_s == 300; }));
  const auto sent = Clock::now();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().commanded_vel_mm_s == 0; }));
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - sent).count(), 0.3);
  EXPECT_EQ(driver.Status().watchdog_stops, 1);
  ASSERT_TRUE(WaitUntil([&] { return robot.emulator().Counters().target_vel_mm_s == 0; }));
}

TEST(ArcosDriver, MotorsServiceAndOdometryReset) {
  EmulatedRobot robot;
  ArcosDriver driver(Options(robot), robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().motors_enabled; }));
  driver.EnableMotors(false);
  ASSERT_TRUE(WaitUntil([&] { return !driver.Status().motors_enabled; }));
  EXPECT_FALSE(robot.emulator().Counters().motors_enabled);
  driver.SetVelocities(300, 0);  // disabled motors do not move
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(robot.world().State().vel_mm_s, 0.0);
  driver.EnableMotors(true);
  ASSERT_TRUE(WaitUntil([&] {
    driver.SetVelocities(300, 0);
    return driver.GetPose().x_mm > 100;
  }));
  driver.SetVelocities(0, 0);
  driver.ResetOdometry();
  ASSERT_TRUE(WaitUntil([&] { return std::abs(driver.GetPose().x_mm) < 30; }));
}

TEST(ArcosDriver, OlderFirmwareAndAllSonarsInOneSip) {
  // A SIP without ARCOS's blocks (rotation from the wheel speeds and
  // DiffConvFactor, battery from the 1-byte field) carrying all 16 sonars.
  EmulatedRobot robot([](ArcosEmulatorOptions* o) {
    o->arcos_blocks = false;
    o->sonars_per_sip = 16;
    o->battery_v = 11.9;
  });
  ArcosDriver driver(Options(robot), robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().motors_enabled; }));
  EXPECT_EQ(driver.Status().sonar_mm.size(), 16u);
  EXPECT_NEAR(driver.Status().battery_v, 11.9, 1e-9);
  // 10 deg/s: wheels at -/+ round(0.174533 / 0.0056) = 31 mm/s, read back as
  // 31 * 0.0056 rad/s = 9.947 deg/s.
  ASSERT_TRUE(WaitUntil([&] {
    driver.SetVelocities(0, 10);
    return std::abs(driver.GetRotVel() - 31 * 0.0056 * 180 / 3.14159265358979323846) < 1e-6;
  }));
  driver.SetVelocities(0, 0);
}

TEST(ArcosDriver, RobotWithoutSonars) {
  EmulatedRobot robot([](ArcosEmulatorOptions* o) { o->sonars_per_sip = 0; });
  ArcosDriver driver(Options(robot), robot.params());
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().sips >= 5; }));
  EXPECT_TRUE(driver.Status().sonar_mm.empty());
  EXPECT_EQ(driver.Status().malformed, 0);
}

TEST(ArcosDriver, NoRobotNoCrashAndRetries) {
  ArcosDriverOptions options;
  options.port = "/tmp/arcos_test_no_such_device";
  options.reconnect_max_s = 0.5;
  ArcosDriver driver(options, ArcosParams{});
  driver.Start();
  ASSERT_TRUE(WaitUntil([&] { return driver.Status().connect_failures >= 3; }));
  EXPECT_NE(driver.Status().last_error.find("arcos_test_no_such_device"), std::string::npos);
  driver.SetVelocities(100, 0);  // nowhere to go: ignored
  driver.Stop();
  EXPECT_EQ(driver.Status().state, ArcosDriverState::kStopped);
}

TEST(ArcosDriverOptions, Validation) {
  ArcosDriverOptions o;
  EXPECT_EQ(ValidateOptions(o), "");
  o.baud = 1234;
  EXPECT_NE(ValidateOptions(o).find("baud 1234"), std::string::npos);
  o = ArcosDriverOptions{};
  o.command_timeout_s = 0;
  EXPECT_NE(ValidateOptions(o), "");
  o = ArcosDriverOptions{};
  o.pulse_period_s = 1.5;
  EXPECT_NE(ValidateOptions(o).find("every second"), std::string::npos);
}

}  // namespace
}  // namespace arcos
}  // namespace bayes_imitation
