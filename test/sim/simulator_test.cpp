#include "bayes_imitation/sim/simulator.h"
#include "bayes_imitation/sim/scan_feed.h"

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace sim {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

WorldSpec BoxWorld() { return LoadWorld(kSource + "/worlds/box.yaml"); }

TEST(SimulatorTest, StartsAtTheStartPoseWithAScan) {
  Simulator sim(BoxWorld(), SimOptions());
  EXPECT_EQ(sim.TruePose().x_mm, 2000);
  EXPECT_EQ(sim.TruePose().y_mm, 1500);
  EXPECT_EQ(sim.GetPose().x_mm, 2000);  // odometry starts at the start pose
  ASSERT_TRUE(sim.LatestScan().has_value());
  EXPECT_EQ(sim.LatestScan()->time_s, 0.0);
  EXPECT_FALSE(sim.IsBumped());
}

// Box2D's profile timer is off (src/sim/box2d_profile_timer.cc): steps that
// take CPU time leave b2World::GetProfile() at zero. With Box2D's own timer
// the step time of 2000 steps of a turning robot is well above zero.
TEST(SimulatorTest, Box2dProfileTimerIsOff) {
  Simulator sim(BoxWorld(), SimOptions());
  sim.SetRotVel(60);
  float total_ms = 0.0f;
  for (int i = 0; i < 2000; ++i) {
    sim.Step();
    total_ms += sim.world().GetProfile().step;
  }
  EXPECT_EQ(total_ms, 0.0f);
  b2Timer timer;
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);
}

TEST(SimulatorTest, LaserRunsAtTenHertz) {
  Simulator sim(BoxWorld(), SimOptions());
  sim.StepFor(1.0);
  EXPECT_EQ(sim.scan_count(), 11);  // t = 0, 0.1, ..., 1.0
  EXPECT_NEAR(sim.LatestScan()->time_s, 1.0, 1e-9);
  sim.StepFor(0.05);
  EXPECT_NEAR(sim.LatestScan()->time_s, 1.0, 1e-9);  // the next one is due at 1.1
}

TEST(SimulatorTest, CommandedArcEndsAtTheAnalyticPose) {
  Simulator sim(BoxWorld(), SimOptions());
  const double v = 200, w = 20;  // mm/s, deg/s: radius 573 mm, clear of the walls
  sim.SetVel(v);
  sim.SetRotVel(w);
  sim.StepFor(1.5);  // 0.67 s to reach 200 mm/s, 0.2 s to reach 20 deg/s
  EXPECT_NEAR(sim.GetVel(), v, 1e-3);
  EXPECT_NEAR(sim.GetRotVel(), w, 1e-3);
  const Pose2D p1 = sim.TruePose();
  const double t = 6.0;
  sim.StepFor(t);
  // Constant twist: a circle of radius v / w about the turning centre.
  const double r = v / (w * M_PI / 180), th1 = p1.theta_deg * M_PI / 180, th2 = th1 + w * t * M_PI / 180;
  const double x2 = p1.x_mm + r * (std::sin(th2) - std::sin(th1));
  const double y2 = p1.y_mm - r * (std::cos(th2) - std::cos(th1));
  const Pose2D p2 = sim.TruePose();
  EXPECT_NEAR(p2.x_mm, x2, 1.0);
  EXPECT_NEAR(p2.y_mm, y2, 1.0);
  EXPECT_NEAR(AngleDiffDeg(p2.theta_deg, p1.theta_deg + w * t), 0, 0.01);
  // Odometry saw exactly the same motion.
  EXPECT_NEAR(sim.GetPose().x_mm, p2.x_mm, 0.5);
  EXPECT_NEAR(sim.GetPose().y_mm, p2.y_mm, 0.5);
  EXPECT_FALSE(sim.IsBumped());
}

TEST(SimulatorTest, AccelerationLimitsAreRespected) {
  Simulator sim(BoxWorld(), SimOptions());
  sim.SetVel(1000);
  const double dt = sim.time_step_s();
  double previous = 0;
  // Speeding up: at most 300 mm/s^2; from rest, v(t) = 300 t.
  for (int i = 1; i <= 200; ++i) {
    sim.Step();
    EXPECT_LE(sim.GetVel() - previous, 300 * dt + 1e-3);
    EXPECT_NEAR(sim.GetVel(), 300 * i * dt, 1e-3);
    previous = sim.GetVel();
  }
  // At 600 mm/s stop: 600 mm/s^2 stops it in 1 s over 300 mm (v^2 / 2a).
  const double x0 = sim.TruePose().x_mm;
  sim.SetVel(0);
  for (int i = 1; i <= 150; ++i) {
    sim.Step();
    EXPECT_GE(sim.GetVel() - previous, -600 * dt - 1e-3);
    previous = sim.GetVel();
  }
  EXPECT_NEAR(sim.GetVel(), 0, 1e-6);
  EXPECT_NEAR(sim.TruePose().x_mm - x0, 300, 3.5);  // per-step discretisation: v dt / 2
  // Rotation: 100 deg/s^2 to 100 deg/s takes 1 s and turns 50 degrees.
  const double th0 = sim.TruePose().theta_deg;
  sim.SetRotVel(100);
  sim.StepFor(1.0);
  EXPECT_NEAR(sim.GetRotVel(), 100, 1e-3);
  EXPECT_NEAR(AngleDiffDeg(sim.TruePose().theta_deg, th0), 50, 0.6);
}

TEST(SimulatorTest, DrivingIntoAWallBumpsAndDoesNotPassThrough) {
  Simulator sim(BoxWorld(), SimOptions());
  sim.SetVel(1000);
  // Front at 2150 mm, wall at 4000: 1666.7 mm to reach 1000 mm/s (3.333 s),
  // then 183.3 mm at 1000 mm/s: contact at about 3.517 s.
  bool seen = false;
  for (int i = 0; i < 600; ++i) {
    sim.Step();
    // Box2D keeps a 5 mm linear slop; the body must never get further.
    ASSERT_LE(sim.TruePose().x_mm + 150, 4000 + 5.0) << "t=" << sim.time_s();
    if (sim.IsBumped() && !seen) {
      seen = true;
      EXPECT_NEAR(sim.time_s(), 3.517, 0.03);
    }
  }
  ASSERT_TRUE(seen);
  ASSERT_EQ(sim.bumps().size(), 1u);
  const BumpEvent& bump = sim.bumps()[0];
  EXPECT_EQ(bump.obstacle, "wall_east");
  EXPECT_NEAR(bump.time_s, 3.517, 0.03);
  EXPECT_NEAR(bump.where.x_mm, 4000, 15);
  EXPECT_NEAR(bump.where.y_mm, 1500, 151);
  EXPECT_TRUE(sim.IsBumped());
  EXPECT_TRUE(sim.IsStalled());  // wheels at 1000 mm/s, body still
  EXPECT_NEAR(sim.GetVel(), 0, 20);
  EXPECT_NEAR(sim.TruePose().x_mm + 150, 4000, 3.0);  // its front rests at the wall
  // Backing off ends the contact.
  sim.SetVel(-300);
  sim.StepFor(2.0);
  EXPECT_FALSE(sim.IsBumped());
  EXPECT_FALSE(sim.IsStalled());
}

TEST(SimulatorTest, AriaSizedRobotStopsWithItsOwnFrontAtTheWall) {
  // 511 x 425 mm: the front is 255.5 mm ahead of base_link; laser at 160 mm (URDF).
  Simulator sim(LoadWorld(kSource + "/test/sim/worlds/box_aria.yaml"), SimOptions());
  EXPECT_NEAR(sim.laser().mount().x_mm, 160, 1e-9);
  EXPECT_NEAR(sim.LatestScan()->ranges_mm[80], 4000 - 2160, 1);
  EXPECT_FALSE(sim.PoseIsFree(Pose2D{250, 1500, 0}));  // would reach x = -5.5
  EXPECT_TRUE(sim.PoseIsFree(Pose2D{265, 1500, 0}));   // 9.5 mm clear
  sim.SetVel(1000);
  sim.StepFor(8.0);
  ASSERT_FALSE(sim.bumps().empty());
  EXPECT_NEAR(sim.TruePose().x_mm + 255.5, 4000, 3.0);
  EXPECT_LE(sim.TruePose().x_mm + 255.5, 4000 + 5);
}

TEST(SimulatorTest, FastDiagonalHitOnAThinObstacleDoesNotTunnel) {
  // 1000 mm/s at 45 degrees into a corner: still stopped by the walls.
  Simulator sim(BoxWorld(), SimOptions());
  ASSERT_TRUE(sim.PlaceRobot(Pose2D{3000, 2000, 45}));
  sim.SetVel(1000);
  sim.StepFor(5.0);
  EXPECT_FALSE(sim.bumps().empty());
  EXPECT_LT(sim.TruePose().x_mm, 4000);
  EXPECT_LT(sim.TruePose().y_mm, 3000);
}

TEST(SimulatorTest, LiftAndReplaceMovesTheRobotButNotOdometry) {
  Simulator sim(BoxWorld(), SimOptions());
  sim.SetVel(500);
  sim.StepFor(2.0);
  const Pose2D odom = sim.GetPose();
  EXPECT_TRUE(sim.PlaceRobot(Pose2D{1000, 1000, 90}));
  EXPECT_EQ(sim.GetVel(), 0);
  EXPECT_NEAR(sim.TruePose().x_mm, 1000, 1e-3);
  EXPECT_NEAR(sim.TruePose().theta_deg, 90, 1e-4);
  EXPECT_EQ(sim.GetPose().x_mm, odom.x_mm);
  // The command was cleared: the robot stays put.
  sim.StepFor(1.0);
  EXPECT_NEAR(sim.TruePose().y_mm, 1000, 1e-3);
  // Into a wall is refused and leaves the robot where it was.
  EXPECT_FALSE(sim.PlaceRobot(Pose2D{50, 1000, 0}));
  EXPECT_NEAR(sim.TruePose().x_mm, 1000, 1e-3);
}

// A placement takes a scan where the robot was put down: the loops that
// place the robot (varied starts, lift, kidnap) must not decide on the scan
// of the pose it was lifted from. By hand in the 4000 x 3000 mm box with the
// laser 100 mm ahead of the base (urdf/p3dx.urdf), no noise: at the start
// (2000, 1500, 0) the forward beam (index 80) reads 4000 - 2100 = 1900 mm and
// the rightmost (index 0, -80 deg) 1500 / sin 80 = 1523 mm; put down at
// (1000, 800, 90) the laser sits at (1000, 900): forward 3000 - 900 = 2100 mm,
// the rightmost beam (world heading 10 deg) reaches x = 4000 after
// 3000 / cos 10 = 3046 mm (at y = 900 + 3000 tan 10 = 1429, inside the box).
TEST(SimulatorTest, PlacementTakesTheNextScanAtTheNewPose) {
  Simulator sim(BoxWorld(), SimOptions());
  ASSERT_TRUE(sim.LatestScan().has_value());
  EXPECT_EQ(sim.scan_count(), 1);
  EXPECT_NEAR(sim.LatestScan()->ranges_mm[80], 1900, 1.0);
  EXPECT_NEAR(sim.LatestScan()->ranges_mm[0], 1523, 1.0);

  // At time 0, before any step (a varied start): the scan is retaken.
  ASSERT_TRUE(sim.PlaceRobot(Pose2D{1000, 800, 90}));
  EXPECT_EQ(sim.scan_count(), 2);
  EXPECT_EQ(sim.LatestScan()->time_s, 0.0);
  EXPECT_NEAR(sim.LatestScan()->ranges_mm[80], 2100, 1.0);
  EXPECT_NEAR(sim.LatestScan()->ranges_mm[0], 3046, 1.0);

  // Mid-run, between two scans (a kidnap): a new scan at once, stamped now.
  sim.StepFor(1.23);
  const int64_t before = sim.scan_count();
  ASSERT_TRUE(sim.PlaceRobot(Pose2D{2000, 1500, 0}));
  EXPECT_EQ(sim.scan_count(), before + 1);
  EXPECT_NEAR(sim.LatestScan()->time_s, sim.time_s(), 1e-9);
  EXPECT_NEAR(sim.LatestScan()->ranges_mm[80], 1900, 1.0);
  EXPECT_NEAR(sim.LatestScan()->ranges_mm[0], 1523, 1.0);

  // A refused placement leaves the robot and its scan.
  EXPECT_FALSE(sim.PlaceRobot(Pose2D{50, 1000, 0}));
  EXPECT_EQ(sim.scan_count(), before + 1);
  EXPECT_NEAR(sim.LatestScan()->ranges_mm[80], 1900, 1.0);
}

// sim_node's loop (callbacks, a step, then the scan topic): a placement
// right after a step that took a scheduled scan is stamped with that scan's
// time; the topic must not get a second scan with that stamp. The box world
// steps 10 ms, the laser scans at 10 Hz: scheduled scans at 0.1, 0.2, ... s.
TEST(SimulatorTest, TheScanFeedGivesEachScanOnceAndOneScanPerStamp) {
  Simulator sim(BoxWorld(), SimOptions());
  ScanFeed feed;
  std::vector<double> stamps, forward_mm;
  const auto tick = [&]() {  // one iteration of sim_node's loop after its callbacks
    sim.Step();
    if (const std::optional<Scan> scan = feed.Next(sim)) {
      stamps.push_back(scan->time_s);
      forward_mm.push_back(scan->ranges_mm[80]);
    }
  };
  for (int i = 0; i < 10; ++i) tick();  // the first scan (0 s), then the scheduled one at 0.1 s
  ASSERT_EQ(stamps.size(), 2u);
  EXPECT_NEAR(stamps[1], 0.1, 1e-9);
  // set_pose in the next iteration's callbacks: the placement scan is stamped 0.1 s too.
  ASSERT_TRUE(sim.PlaceRobot(Pose2D{1000, 800, 90}));
  EXPECT_NEAR(sim.LatestScan()->time_s, 0.1, 1e-9);
  tick();
  EXPECT_EQ(stamps.size(), 2u);  // left out: its stamp is out already
  // A placement between two scheduled scans (at 0.12 s) gets its own stamp
  // and shows the placed robot: forward 3000 - 900 = 2100 mm (see above);
  // from the start (2000, 1500, 0) it was 1900 mm.
  EXPECT_NEAR(forward_mm[1], 1900, 1.0);
  tick();
  ASSERT_TRUE(sim.PlaceRobot(Pose2D{1000, 800, 90}));
  tick();
  ASSERT_EQ(stamps.size(), 3u);
  EXPECT_NEAR(stamps[2], 0.12, 1e-9);
  EXPECT_NEAR(forward_mm[2], 2100, 1.0);
  for (int i = 0; i < 7; ++i) tick();  // to 0.2 s: the next scheduled scan
  ASSERT_EQ(stamps.size(), 4u);
  EXPECT_NEAR(stamps[3], 0.2, 1e-9);
  // No step between two calls: nothing new.
  EXPECT_FALSE(feed.Next(sim));
}

TEST(SimulatorTest, SampledStartsAreFreeInsideTheRegionAndNotFacingAWall) {
  const WorldSpec world = LoadWorld(kSource + "/worlds/scenario1.yaml");
  Simulator sim(world, SimOptions());
  const StartRegion& region = world.start_regions[0];
  std::mt19937_64 rng(3);
  for (int i = 0; i < 50; ++i) {
    const auto pose = sim.SampleStartPose(region, &rng);
    ASSERT_TRUE(pose.has_value());
    EXPECT_GE(pose->x_mm, region.x_mm.first);
    EXPECT_LE(pose->x_mm, region.x_mm.second);
    EXPECT_GE(pose->theta_deg, region.theta_deg.first);
    EXPECT_LE(pose->theta_deg, region.theta_deg.second);
    EXPECT_TRUE(sim.PoseIsFree(*pose));
    ASSERT_TRUE(sim.PlaceRobot(*pose));
    sim.StepFor(0.1);  // take a scan from there
    EXPECT_GE(sim.LatestScan()->ranges_mm[80], 600 + 150 - 100 - 2);
  }
}

// Runs a varied command sequence and records every step's pose bits and scans.
std::vector<double> Trajectory(uint64_t seed) {
  SimOptions options;
  options.seed = seed;
  options.noise_stddev_mm = 15;
  options.dropout_probability = 0.05;
  Simulator sim(LoadWorld(kSource + "/worlds/scenario1.yaml"), options);
  std::vector<double> out;
  for (int i = 0; i < 3000; ++i) {
    if (i % 150 == 0) {
      sim.SetVel(100 + (i * 37) % 700);
      sim.SetRotVel(-60 + (i * 13) % 120);
    }
    sim.Step();
    const Pose2D p = sim.TruePose();
    out.insert(out.end(), {p.x_mm, p.y_mm, p.theta_deg, sim.GetVel()});
    if (i % 10 == 9) {
      // One copy: LatestScan() returns by value, so begin() and end() of two
      // calls point into two temporaries (ASan: stack-buffer-overflow).
      const Scan scan = *sim.LatestScan();
      out.insert(out.end(), scan.ranges_mm.begin(), scan.ranges_mm.end());
    }
  }
  out.push_back(static_cast<double>(sim.bumps().size()));
  return out;
}

TEST(SimulatorTest, SameSeedGivesBitIdenticalRuns) {
  const std::vector<double> a = Trajectory(11), b = Trajectory(11), c = Trajectory(12);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  ASSERT_EQ(a.size(), c.size());
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);  // the noise differs
}

// Odometry as a real robot has it (issue 17), against hand computation.
// Drives straight ahead at 300 mm/s and stops so that the true path is about
// `mm` long: braking from 300 mm/s at the robot file's 600 mm/s^2 takes
// 300^2 / (2 * 600) = 75 mm.
void DriveStraight(Simulator* sim, double mm) {
  sim->SetVel(300);
  while (sim->travelled_mm() < mm - 75.0) sim->Step();
  sim->SetVel(0);
  sim->StepFor(2.0);
}

TEST(SimulatorTest, OdometryScaleErrorStretchesTheDistance) {
  SimOptions options;
  options.odometry.scale_error = 0.02;  // 2 %
  Simulator sim(BoxWorld(), options);   // from (2000, 1500) heading east, origin world
  DriveStraight(&sim, 1000.0);
  const Pose2D truth = sim.TruePose(), odom = sim.GetPose();
  ASSERT_NEAR(truth.x_mm - 2000.0, 1000.0, 5.0);
  // 1000 mm driven read 1020 mm: 2000 + 1.02 * driven.
  EXPECT_NEAR(odom.x_mm, 2000.0 + 1.02 * (truth.x_mm - 2000.0), 0.1);
  EXPECT_NEAR(odom.x_mm - 2000.0, 1020.0, 5.1);
  EXPECT_NEAR(odom.y_mm, 1500.0, 0.1);
  EXPECT_NEAR(odom.theta_deg, 0.0, 1e-3);  // no drift asked
}

TEST(SimulatorTest, OdometryDriftTurnsTheHeadingPerMetre) {
  SimOptions options;
  options.odometry.drift_deg_per_m = 1.0;
  Simulator sim(BoxWorld(), options);
  ASSERT_TRUE(sim.PlaceRobot(Pose2D{500, 1500, 0}));
  sim.StartOdometryAt(Pose2D{500, 1500, 0});
  DriveStraight(&sim, 2000.0);
  const Pose2D truth = sim.TruePose(), odom = sim.GetPose();
  EXPECT_NEAR(truth.theta_deg, 0.0, 1e-3);  // the robot itself drove straight
  // 1 deg per metre over the 2 m driven: 2 deg to the left.
  EXPECT_NEAR(odom.theta_deg, sim.travelled_mm() / 1000.0, 1e-3);
  EXPECT_NEAR(odom.theta_deg, 2.0, 0.005);
  // The odometry's path bends left: an arc of 2 m turning 2 deg ends
  // 2000 * sin(1 deg) = 34.9 mm north (chord at half the turn).
  EXPECT_NEAR(odom.y_mm - 1500.0, sim.travelled_mm() * std::sin(0.5 * odom.theta_deg * M_PI / 180.0), 0.5);
}

TEST(SimulatorTest, OdometryOriginStartReadsZeroAtTheStart) {
  SimOptions options;
  options.odometry.origin = OdometryOrigin::kStart;
  Simulator sim(BoxWorld(), options);
  EXPECT_EQ(sim.GetPose().x_mm, 0.0);  // the world's start is (2000, 1500, 0)
  EXPECT_EQ(sim.GetPose().y_mm, 0.0);
  EXPECT_EQ(sim.GetPose().theta_deg, 0.0);
  // A run started at (1000, 1000) facing north: odometry zero there, and
  // 500 mm forward is +x of the odometry, +y of the world.
  ASSERT_TRUE(sim.PlaceRobot(Pose2D{1000, 1000, 90}));
  sim.StartOdometryAt(Pose2D{1000, 1000, 90});
  EXPECT_EQ(sim.GetPose().x_mm, 0.0);
  DriveStraight(&sim, 500.0);
  EXPECT_NEAR(sim.TruePose().y_mm - 1000.0, sim.travelled_mm(), 0.1);
  EXPECT_NEAR(sim.GetPose().x_mm, sim.travelled_mm(), 0.1);
  EXPECT_NEAR(sim.GetPose().y_mm, 0.0, 0.1);
  EXPECT_NEAR(sim.GetPose().theta_deg, 0.0, 1e-3);
  // Origin world (the default) reads the true start instead.
  Simulator world_sim(BoxWorld(), SimOptions());
  world_sim.StartOdometryAt(Pose2D{1000, 1000, 90});
  EXPECT_EQ(world_sim.GetPose().x_mm, 1000.0);
  EXPECT_EQ(world_sim.GetPose().theta_deg, 90.0);
}

TEST(SimulatorTest, OdometryOriginParses) {
  EXPECT_EQ(ParseOdometryOrigin("start"), OdometryOrigin::kStart);
  EXPECT_EQ(ParseOdometryOrigin("world"), OdometryOrigin::kWorld);
  EXPECT_THROW(ParseOdometryOrigin("odom"), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace bayes_imitation
