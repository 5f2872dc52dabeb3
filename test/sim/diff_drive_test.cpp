#include "bayes_imitation/sim/diff_drive.h"

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace sim {
namespace {

TEST(RampTowardsTest, AcceleratesAndDeceleratesAtTheirRates) {
  // accel 300, decel 600, dt 0.1: steps of 30 speeding up, 60 slowing down.
  EXPECT_DOUBLE_EQ(RampTowards(0, 1000, 300, 600, 0.1), 30);
  EXPECT_DOUBLE_EQ(RampTowards(990, 1000, 300, 600, 0.1), 1000);  // no overshoot
  EXPECT_DOUBLE_EQ(RampTowards(500, 0, 300, 600, 0.1), 440);
  EXPECT_DOUBLE_EQ(RampTowards(30, 0, 300, 600, 0.1), 0);
  EXPECT_DOUBLE_EQ(RampTowards(0, -1000, 300, 600, 0.1), -30);
  EXPECT_DOUBLE_EQ(RampTowards(-500, 0, 300, 600, 0.1), -440);
  // Reversing: 30 mm/s takes 0.05 s to stop at 600, then 0.05 s at 300 gives -15.
  EXPECT_DOUBLE_EQ(RampTowards(30, -1000, 300, 600, 0.1), -15);
  EXPECT_DOUBLE_EQ(RampTowards(500, -1000, 300, 600, 0.1), 440);
}

TEST(DiffDriveTest, ClampsCommandsToTheRobotLimits) {
  RobotParams params;  // 1000 mm/s, 100 deg/s
  DiffDrive drive(params);
  drive.SetCommand(Twist2D{5000, -300});
  EXPECT_EQ(drive.command().trans_mm_s, 1000);
  EXPECT_EQ(drive.command().rot_deg_s, -100);
  drive.SetCommand(Twist2D{std::numeric_limits<double>::quiet_NaN(), 10});
  EXPECT_EQ(drive.command().trans_mm_s, 0);  // a NaN command stops rather than runs away
}

TEST(DiffDriveTest, ReachesFullSpeedInMaxOverAccel) {
  RobotParams params;
  DiffDrive drive(params);
  drive.SetCommand(Twist2D{1000, 100});
  // 1000 / 300 = 3.33 s for translation, 100 / 100 = 1 s for rotation.
  for (int i = 0; i < 100; ++i) drive.Step(0.01);
  EXPECT_NEAR(drive.velocity().trans_mm_s, 300, 1e-9);
  EXPECT_NEAR(drive.velocity().rot_deg_s, 100, 1e-9);
  for (int i = 0; i < 233; ++i) drive.Step(0.01);
  EXPECT_NEAR(drive.velocity().trans_mm_s, 999, 1e-9);
  drive.Step(0.01);
  EXPECT_EQ(drive.velocity().trans_mm_s, 1000);
  drive.Reset();
  EXPECT_EQ(drive.velocity().trans_mm_s, 0);
  EXPECT_EQ(drive.command().trans_mm_s, 0);
}

}  // namespace
}  // namespace sim
}  // namespace bayes_imitation
