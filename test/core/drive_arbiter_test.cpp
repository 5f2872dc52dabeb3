// The run mode's who-drives rule: takeover, quiet time, pause / resume and the
// scan watchdog. Expected values follow from the options by hand.
#include "bayes_imitation/core/runtime/drive_arbiter.h"

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace {

DriveArbiterOptions Options(double scan_timeout_s, double quiet_s, bool start_paused = false) {
  DriveArbiterOptions options;
  options.scan_timeout_s = scan_timeout_s;
  options.takeover_quiet_s = quiet_s;
  options.start_paused = start_paused;
  return options;
}

TEST(DriveArbiterTest, RobotDrivesUntilTheOperatorCommands) {
  DriveArbiter arbiter(Options(0.5, 2.0));
  EXPECT_EQ(arbiter.CurrentDriver(10.0), Driver::kRobot);
  arbiter.OnOperatorCommand(10.0);
  // The very same instant (the next scan) already belongs to the operator.
  EXPECT_EQ(arbiter.CurrentDriver(10.0), Driver::kOperator);
  EXPECT_EQ(arbiter.CurrentDriver(11.9), Driver::kOperator);
}

TEST(DriveArbiterTest, AutonomyResumesAfterTheQuietTime) {
  DriveArbiter arbiter(Options(0.5, 2.0));
  arbiter.OnOperatorCommand(10.0);
  arbiter.OnOperatorCommand(11.0);  // each command restarts the quiet time
  EXPECT_EQ(arbiter.CurrentDriver(12.9), Driver::kOperator);
  EXPECT_EQ(arbiter.CurrentDriver(13.0), Driver::kRobot);
  EXPECT_EQ(arbiter.CurrentDriver(20.0), Driver::kRobot);
}

TEST(DriveArbiterTest, ZeroQuietTimeWaitsForTheResumeKey) {
  DriveArbiter arbiter(Options(0.5, 0.0));
  arbiter.OnOperatorCommand(1.0);
  EXPECT_EQ(arbiter.CurrentDriver(1000.0), Driver::kOperator);
  arbiter.EndTakeover();
  EXPECT_EQ(arbiter.CurrentDriver(1000.0), Driver::kRobot);
}

TEST(DriveArbiterTest, EndTakeoverHandsBackAtOnce) {
  DriveArbiter arbiter(Options(0.5, 5.0));
  arbiter.OnOperatorCommand(1.0);
  arbiter.EndTakeover();
  EXPECT_EQ(arbiter.CurrentDriver(1.1), Driver::kRobot);
  // A later command takes over again.
  arbiter.OnOperatorCommand(1.2);
  EXPECT_EQ(arbiter.CurrentDriver(1.3), Driver::kOperator);
}

TEST(DriveArbiterTest, PauseStopsTheRobotButTheOperatorMayStillDrive) {
  DriveArbiter arbiter(Options(0.5, 2.0));
  arbiter.SetAutonomyEnabled(false);
  EXPECT_FALSE(arbiter.autonomy_enabled());
  EXPECT_EQ(arbiter.CurrentDriver(1.0), Driver::kPaused);
  arbiter.OnOperatorCommand(1.0);
  EXPECT_EQ(arbiter.CurrentDriver(1.5), Driver::kOperator);
  // Quiet again: paused, not robot.
  EXPECT_EQ(arbiter.CurrentDriver(3.5), Driver::kPaused);
}

TEST(DriveArbiterTest, ResumeEndsATakeoverAndUnpauses) {
  DriveArbiter arbiter(Options(0.5, 2.0, /*start_paused=*/true));
  EXPECT_EQ(arbiter.CurrentDriver(0.0), Driver::kPaused);
  arbiter.OnOperatorCommand(1.0);
  arbiter.SetAutonomyEnabled(true);
  EXPECT_TRUE(arbiter.autonomy_enabled());
  EXPECT_EQ(arbiter.CurrentDriver(1.1), Driver::kRobot);
}

TEST(DriveArbiterTest, WatchdogExpiresAfterTheScanTimeout) {
  DriveArbiter arbiter(Options(0.5, 2.0));
  EXPECT_TRUE(arbiter.ScanWatchdogExpired(0.0)) << "no scan yet: the robot must not move";
  arbiter.OnValidScan(1.0);
  EXPECT_FALSE(arbiter.ScanWatchdogExpired(1.0));
  EXPECT_FALSE(arbiter.ScanWatchdogExpired(1.5));
  EXPECT_TRUE(arbiter.ScanWatchdogExpired(1.51));
  arbiter.OnValidScan(1.6);
  EXPECT_FALSE(arbiter.ScanWatchdogExpired(1.7));
}

TEST(DriveArbiterTest, WatchdogAlsoExpiresOnTheSteadyClockWhenTheSessionClockFreezes) {
  DriveArbiter arbiter(Options(0.5, 2.0));
  arbiter.OnValidScan(10.0, 100.0);  // sim time 10 s, wall 100 s
  EXPECT_FALSE(arbiter.ScanWatchdogExpired(10.0, 100.5));
  // /clock frozen at 10 s: 0.51 s of wall time without a scan stops the robot.
  EXPECT_TRUE(arbiter.ScanWatchdogExpired(10.0, 100.51));
  // Either clock suffices: sim time running ahead of the wall (speed > 1).
  EXPECT_TRUE(arbiter.ScanWatchdogExpired(10.51, 100.1));
  // Without a steady time the session's clock alone decides, as before.
  EXPECT_FALSE(arbiter.ScanWatchdogExpired(10.0));
  arbiter.OnValidScan(10.1, 101.0);
  EXPECT_FALSE(arbiter.ScanWatchdogExpired(10.1, 101.4));
  // A scan fed without a steady time keeps the last steady stamp.
  arbiter.OnValidScan(10.2);
  EXPECT_TRUE(arbiter.ScanWatchdogExpired(10.2, 101.6));
}

TEST(DriveArbiterTest, DriverNames) {
  EXPECT_EQ(ToString(Driver::kRobot), "robot");
  EXPECT_EQ(ToString(Driver::kOperator), "operator");
  EXPECT_EQ(ToString(Driver::kPaused), "paused");
}

}  // namespace
}  // namespace bayes_imitation
