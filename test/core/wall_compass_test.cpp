// The wall compass of docs/models.md ("config_side"): a scan's dominant wall
// direction modulo 90 degrees and the wall-aligned odometry, against hand
// computation on scans of straight walls.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "left_wall_scans.h"

#include "bayes_imitation/core/features/wall_compass.h"

namespace bayes_imitation {
namespace {

constexpr double kRad = M_PI / 180.0;

StepContext At(double x, double y, double theta, double t) {
  StepContext c;
  c.odometry = Pose2D{x, y, theta};
  c.run_time_s = t;
  return c;
}

// A wall ahead at distance d, perpendicular to the heading turned by
// `turned_deg`: beam i hits it at d / cos(theta_i + turned) when that is
// positive, capped at 3995.
Scan FrontWall(double d_mm, double turned_deg) {
  Scan scan = Readings();
  for (int i = 0; i < kScanBeams; ++i) {
    const double c = std::cos((BeamAngleDeg(i) + turned_deg) * kRad);
    if (c > 0) scan.ranges_mm[i] = std::min(kMaxRangeMm, d_mm / c);
  }
  return scan;
}

TEST(WallCompassTest, WrapQuarter) {
  EXPECT_DOUBLE_EQ(WrapQuarterDeg(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapQuarterDeg(50.0), -40.0);   // 50 - 90
  EXPECT_DOUBLE_EQ(WrapQuarterDeg(100.0), 10.0);   // 100 - 90
  EXPECT_DOUBLE_EQ(WrapQuarterDeg(-100.0), -10.0); // -100 + 90
  EXPECT_DOUBLE_EQ(WrapQuarterDeg(-45.0), -45.0);  // the interval is [-45, 45)
  EXPECT_DOUBLE_EQ(WrapQuarterDeg(45.0), -45.0);
  EXPECT_DOUBLE_EQ(WrapQuarterDeg(-190.0), -10.0); // -190 + 180
}

TEST(WallCompassTest, ParallelWallIsZero) {
  // The wall y = 450 in the robot frame: every chord runs along +x.
  const std::optional<WallDirection> wall = WallDirectionOf(LeftWall(450, 0));
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->direction_deg, 0.0, 1e-9);
  EXPECT_GE(wall->support, WallCompassGeometry::kMinSupport);
  EXPECT_EQ(wall->support, wall->chords);  // one straight wall: every chord agrees
}

TEST(WallCompassTest, TurnedWallGivesMinusTheTurn) {
  // Turned 10 deg towards the wall, the wall runs at -10 deg in the robot
  // frame (a point at beam angle a lies at a + 10 in the wall's frame).
  const std::optional<WallDirection> towards = WallDirectionOf(LeftWall(450, 10));
  ASSERT_TRUE(towards);
  EXPECT_NEAR(towards->direction_deg, -10.0, 1e-9);
  const std::optional<WallDirection> away = WallDirectionOf(LeftWall(400, -30));
  ASSERT_TRUE(away);
  EXPECT_NEAR(away->direction_deg, 30.0, 1e-9);
  // A wall ahead, perpendicular to a heading turned by 20 deg: its chords run
  // at 90 - 20 = 70 deg, which is -20 modulo 90.
  const std::optional<WallDirection> front = WallDirectionOf(FrontWall(1500, 20));
  ASSERT_TRUE(front);
  EXPECT_NEAR(front->direction_deg, -20.0, 1e-9);
}

TEST(WallCompassTest, CornerOfTwoWallsAgrees) {
  // A wall ahead at 1200 mm and one on the left at 500 mm, both turned by
  // 15 deg: the two walls are 90 deg apart, so both vote for -15. (A few
  // chords that end just past the corner pass the flatness test a few
  // degrees off, hence the tolerance.)
  Scan scan = FrontWall(1200, 15);
  const Scan left = LeftWall(500, 15);
  for (int i = 0; i < kScanBeams; ++i) scan.ranges_mm[i] = std::min(scan.ranges_mm[i], left.ranges_mm[i]);
  const std::optional<WallDirection> wall = WallDirectionOf(scan);
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->direction_deg, -15.0, 0.5);
}

TEST(WallCompassTest, NothingSeenIsNoDirection) {
  EXPECT_FALSE(WallDirectionOf(Readings()));  // every reading at the range limit
  Scan invalid;
  invalid.ranges_mm.fill(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(WallDirectionOf(invalid));
  // Five isolated readings: no chord has a middle beam.
  EXPECT_FALSE(WallDirectionOf(Readings({{10, 800}, {40, 900}, {80, 1000}, {120, 700}, {150, 600}})));
}

TEST(WallCompassTest, AlignedRotatesAboutTheOrigin) {
  // Turned 10 deg towards the left wall: heading = 10 modulo 90. The odometry
  // says 0 deg, so the correction is +10 and (1000, 0) turns into
  // (1000 cos 10, 1000 sin 10) = (984.81, 173.65).
  const std::optional<Pose2D> p = WallAlignedOdometry::Aligned(LeftWall(450, 10), Pose2D{1000, 0, 0});
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x_mm, 984.808, 1e-3);
  EXPECT_NEAR(p->y_mm, 173.648, 1e-3);
  EXPECT_NEAR(p->theta_deg, 10.0, 1e-9);
  // The odometry reads 95 deg for a heading of 10 modulo 90: 10 - 95 = -85,
  // wrapped +5.
  const std::optional<Pose2D> q = WallAlignedOdometry::Aligned(LeftWall(450, 10), Pose2D{0, 0, 95});
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->theta_deg, 100.0, 1e-9);
  // Without walls the odometry passes through.
  const std::optional<Pose2D> r = WallAlignedOdometry::Aligned(Readings(), Pose2D{1, 2, 3});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->x_mm, 1.0);
  EXPECT_EQ(r->y_mm, 2.0);
  EXPECT_EQ(r->theta_deg, 3.0);
}

TEST(WallCompassTest, OneRunByHand) {
  WallAlignedOdometry frame;
  // t = 0: settling, heading 10 modulo 90, odometry 0 deg: correction 10.
  std::optional<Pose2D> p = frame.Update(LeftWall(450, 10), At(0, 0, 0, 0.0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(frame.correction_deg(), 10.0, 1e-9);
  EXPECT_NEAR(p->x_mm, 0.0, 1e-9);
  EXPECT_NEAR(p->theta_deg, 10.0, 1e-9);
  // t = 0.5: still settling (< 1 s): the odometry (100, 0) turned by 10 deg.
  p = frame.Update(LeftWall(450, 10), At(100, 0, 0, 0.5));
  EXPECT_NEAR(p->x_mm, 98.481, 1e-3);  // 100 cos 10
  EXPECT_NEAR(p->y_mm, 17.365, 1e-3);  // 100 sin 10
  // t = 1.5: tracking. The increment (100, 0) turned by the correction in
  // force (10) is added: (196.962, 34.730). The scan says 12 modulo 90, the
  // odometry 0 and the correction 10: residual 2, within the 10 deg gate;
  // the correction moves by 0.05 x 2 = 0.1 to 10.1.
  p = frame.Update(LeftWall(450, 12), At(200, 0, 0, 1.5));
  EXPECT_NEAR(p->x_mm, 196.962, 1e-3);
  EXPECT_NEAR(p->y_mm, 34.730, 1e-3);
  EXPECT_NEAR(frame.correction_deg(), 10.1, 1e-9);
  EXPECT_NEAR(p->theta_deg, 10.1, 1e-9);
  // t = 1.6: a residual of 30 - 5 - 10.1 = 14.9 is beyond the gate: no change;
  // the odometry turned to 5 deg and moved (0, 100): turned by 10.1,
  // (-17.537, 98.450) is added.
  p = frame.Update(LeftWall(450, 30), At(200, 100, 5, 1.6));
  EXPECT_NEAR(frame.correction_deg(), 10.1, 1e-9);
  EXPECT_NEAR(p->x_mm, 196.962 - 17.537, 1e-3);
  EXPECT_NEAR(p->y_mm, 34.730 + 98.450, 1e-3);
  EXPECT_NEAR(p->theta_deg, 15.1, 1e-9);
  // A step without odometry changes nothing.
  EXPECT_FALSE(frame.Update(LeftWall(450, 10), StepContext{}));
  // A new run (the run time starts again): settling from scratch; the scan
  // says -20 modulo 90 (LeftWall turned -20), the odometry 0.
  p = frame.Update(LeftWall(450, -20), At(0, 0, 0, 0.0));
  EXPECT_NEAR(frame.correction_deg(), -20.0, 1e-9);
  EXPECT_NEAR(p->x_mm, 0.0, 1e-9);
  EXPECT_NEAR(p->theta_deg, -20.0, 1e-9);
}

TEST(WallCompassTest, WithoutWallsTheOdometryPassesThrough) {
  WallAlignedOdometry frame;
  std::optional<Pose2D> p = frame.Update(Readings(), At(300, -200, 40, 0.0));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->x_mm, 300.0);
  EXPECT_EQ(p->y_mm, -200.0);
  EXPECT_EQ(p->theta_deg, 40.0);
  EXPECT_FALSE(frame.aligned());
  // Long after the start and still no wall: settling goes on, the pose is
  // the odometry.
  p = frame.Update(Readings(), At(500, 0, 40, 5.0));
  EXPECT_EQ(p->x_mm, 500.0);
  // The first wall seen aligns at once, about the odometry's origin:
  // heading 10 modulo 90, odometry 40: correction 10 - 40 = -30.
  p = frame.Update(LeftWall(450, 10), At(500, 0, 40, 5.1));
  EXPECT_TRUE(frame.aligned());
  EXPECT_NEAR(frame.correction_deg(), -30.0, 1e-9);
  EXPECT_NEAR(p->x_mm, 500 * std::cos(-30 * kRad), 1e-9);
  EXPECT_NEAR(p->y_mm, 500 * std::sin(-30 * kRad), 1e-9);
}

}  // namespace
}  // namespace bayes_imitation
