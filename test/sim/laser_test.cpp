#include "bayes_imitation/sim/laser.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/sim/simulator.h"
#include "bayes_imitation/sim/urdf_mount.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace sim {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

struct Segment {
  PointMm a, b;
};

// Independent of Box2D: distance along a ray to the nearest segment, by the
// parametric line-line intersection, in double precision.
double RayToSegments(PointMm origin, double angle_rad, const std::vector<Segment>& segments) {
  const double dx = std::cos(angle_rad), dy = std::sin(angle_rad);
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) {
    const double ex = s.b.x_mm - s.a.x_mm, ey = s.b.y_mm - s.a.y_mm;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-12) continue;
    const double wx = s.a.x_mm - origin.x_mm, wy = s.a.y_mm - origin.y_mm;
    const double t = (wx * ey - wy * ex) / denom;  // along the ray
    const double u = (wx * dy - wy * dx) / denom;  // along the segment
    if (t >= 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

std::vector<Segment> InnerWalls(double w, double h) {
  return {{{0, 0}, {w, 0}}, {{w, 0}, {w, h}}, {{w, h}, {0, h}}, {{0, h}, {0, 0}}};
}

void AddPolygon(const std::vector<PointMm>& v, std::vector<Segment>* segments) {
  for (size_t i = 0; i < v.size(); ++i) segments->push_back({v[i], v[(i + 1) % v.size()]});
}

// Every beam of a scan against the hand-computed distance from the laser
// origin (mount 100 mm ahead of base_link, from the URDF).
// Returns how many beams the hand computation clipped to 3995.
int ExpectScanMatches(Simulator* sim, const Pose2D& pose, const std::vector<Segment>& segments) {
  EXPECT_TRUE(sim->PlaceRobot(pose)) << pose.x_mm << " " << pose.y_mm;
  SimLaser laser(sim->spec().robot.laser, Pose2D{100, 0, 0}, 1);
  const Scan scan = laser.Sense(sim->world(), sim->robot_body(), 2.5);
  EXPECT_EQ(scan.time_s, 2.5);
  const double heading = pose.theta_deg * M_PI / 180.0;
  const PointMm origin{pose.x_mm + 100 * std::cos(heading), pose.y_mm + 100 * std::sin(heading)};
  int clipped = 0;
  for (int i = 0; i < kScanBeams; ++i) {
    const double beam = heading + BeamAngleDeg(i) * M_PI / 180.0;
    double expected = RayToSegments(origin, beam, segments);
    if (expected > 3995) {
      expected = 3995;
      ++clipped;
    }
    // Integer mm; Box2D works in float, so a reading may round the other way.
    EXPECT_EQ(scan.ranges_mm[i], std::round(scan.ranges_mm[i])) << "beam " << i;
    EXPECT_NEAR(scan.ranges_mm[i], std::round(expected), 1.0) << "beam " << i << " pose "
                                                             << pose.x_mm << "," << pose.y_mm;
  }
  return clipped;
}

TEST(UrdfMountTest, LaserPoseComesFromTheUrdf) {
  // urdf/p3dx.urdf: joint base_link_to_laser at xyz 0.100 0 0.250, no rotation.
  const Pose2D mount = MountFromUrdf(kSource + "/urdf/p3dx.urdf", "base_link", "laser");
  EXPECT_NEAR(mount.x_mm, 100, 1e-9);
  EXPECT_NEAR(mount.y_mm, 0, 1e-9);
  EXPECT_NEAR(mount.theta_deg, 0, 1e-9);
  EXPECT_NEAR(MountFromUrdf(kSource + "/urdf/p3dx_aria.urdf", "base_link", "laser").x_mm, 160, 1e-9);
  EXPECT_THROW(MountFromUrdf(kSource + "/urdf/p3dx.urdf", "base_link", "camera"), WorldError);
  EXPECT_THROW(MountFromUrdf(kSource + "/urdf/missing.urdf", "base_link", "laser"), WorldError);
}

TEST(SimLaserTest, EveryBeamInABoxMatchesHandComputedDistances) {
  const WorldSpec world = LoadWorld(kSource + "/worlds/box.yaml");
  Simulator sim(world, SimOptions());
  EXPECT_NEAR(sim.laser().mount().x_mm, 100, 1e-9);
  const auto walls = InnerWalls(4000, 3000);
  EXPECT_EQ(ExpectScanMatches(&sim, Pose2D{2000, 1500, 0}, walls), 0);
  ExpectScanMatches(&sim, Pose2D{1000, 2500, 120}, walls);
  ExpectScanMatches(&sim, Pose2D{3700, 400, -100}, walls);
}

TEST(SimLaserTest, FarBeamsReadMaxRange) {
  // From (300, 300) facing the far corner, the corner is 4480 mm away: the
  // beams around it see nothing within 3995 and must read exactly 3995.
  const WorldSpec world = LoadWorld(kSource + "/worlds/box.yaml");
  Simulator sim(world, SimOptions());
  EXPECT_GT(ExpectScanMatches(&sim, Pose2D{300, 300, 36.87}, InnerWalls(4000, 3000)), 10);
  SimLaser laser(world.robot.laser, Pose2D{100, 0, 0}, 1);
  const Scan scan = laser.Sense(sim.world(), sim.robot_body(), 0);
  EXPECT_EQ(scan.ranges_mm[80], 3995);
}

TEST(SimLaserTest, ObstaclesAndPolygonsAreSeen) {
  const WorldSpec world = LoadWorld(kSource + "/test/sim/worlds/box_with_obstacle.yaml");
  Simulator sim(world, SimOptions());
  auto segments = InnerWalls(4000, 3000);
  for (const Obstacle& o : world.obstacles) AddPolygon(o.vertices, &segments);
  // Straight ahead: block face at x = 2800, laser at x = 1600.
  ExpectScanMatches(&sim, Pose2D{1500, 1500, 0}, segments);
  SimLaser laser(world.robot.laser, Pose2D{100, 0, 0}, 1);
  EXPECT_EQ(laser.Sense(sim.world(), sim.robot_body(), 0).ranges_mm[80], 1200);
  // Looking north at the triangle (apex up, base at y = 2500).
  ExpectScanMatches(&sim, Pose2D{1200, 1800, 90}, segments);
  EXPECT_EQ(laser.Sense(sim.world(), sim.robot_body(), 0).ranges_mm[80], 2500 - 1900);
  ExpectScanMatches(&sim, Pose2D{2300, 2200, -30}, segments);
}

TEST(SimLaserTest, IgnoresTheRobotsOwnBody) {
  // A laser mounted 200 mm behind base_link looks forward through the robot's
  // own 300 x 300 mm box; it must see the east wall (4000 - 1800 = 2200 mm),
  // not the robot's back 50 mm away.
  const WorldSpec world = LoadWorld(kSource + "/worlds/box.yaml");
  Simulator sim(world, SimOptions());
  SimLaser behind(world.robot.laser, Pose2D{-200, 0, 0}, 1);
  EXPECT_EQ(behind.Sense(sim.world(), sim.robot_body(), 0).ranges_mm[80], 2200);
}

// The culled casts of SenseRaw (b2Fixture::RayCast on the fixtures in each
// beam's sector) read exactly what one b2World::RayCast per beam reads, on
// random free poses of every world, with the laser's own mount and with
// mounts that look sideways and backwards (beams wrapping past +-180 deg),
// and with noise and dropouts drawn in the same order.
TEST(SimLaserTest, CulledCastsEqualBroadPhaseCastsBitForBit) {
  std::mt19937_64 rng(11);
  int poses = 0, hits = 0;
  for (const char* name : {"scenario1", "scenario2", "scenario3", "box"}) {
    const WorldSpec world = LoadWorld(kSource + "/worlds/" + name + ".yaml");
    Simulator sim(world, SimOptions());
    std::uniform_real_distribution<double> x(0, world.width_mm), y(0, world.height_mm), theta(-180, 180);
    for (const Pose2D& mount : {sim.laser().mount(), Pose2D{-200, 50, 90}, Pose2D{0, 0, 175}}) {
      LaserParams params = world.robot.laser;
      SimLaser fast(params, mount, 5), reference(params, mount, 5);
      params.noise_stddev_mm = 8.0;
      params.dropout_probability = 0.05;
      SimLaser fast_noisy(params, mount, 6), reference_noisy(params, mount, 6);
      for (int i = 0; i < 300; ++i) {
        if (!sim.PlaceRobot(Pose2D{x(rng), y(rng), theta(rng)})) continue;
        ++poses;
        const std::vector<double> a = fast.SenseRaw(sim.world(), sim.robot_body());
        const std::vector<double> b = reference.SenseRawBroadPhase(sim.world(), sim.robot_body());
        ASSERT_EQ(a, b) << name << " pose " << i;
        for (double r : a) hits += r < params.max_range_mm;
        const std::vector<double> c = fast_noisy.SenseRaw(sim.world(), sim.robot_body());
        ASSERT_EQ(c, reference_noisy.SenseRawBroadPhase(sim.world(), sim.robot_body())) << name << " pose " << i;
      }
    }
  }
  EXPECT_GT(poses, 1000);
  EXPECT_GT(hits, 100000);  // most beams hit something: the comparison is not all max range
}

TEST(SimLaserTest, NoiseAndDropoutsHaveTheRequestedStatistics) {
  const WorldSpec world = LoadWorld(kSource + "/worlds/box.yaml");
  Simulator sim(world, SimOptions());
  LaserParams clean_params = world.robot.laser;
  LaserParams noisy_params = clean_params;
  noisy_params.noise_stddev_mm = 20;
  noisy_params.dropout_probability = 0.1;
  SimLaser clean(clean_params, Pose2D{100, 0, 0}, 1);
  SimLaser noisy(noisy_params, Pose2D{100, 0, 0}, 42);
  const Scan truth = clean.Sense(sim.world(), sim.robot_body(), 0);
  double sum = 0, sum2 = 0;
  int n = 0, dropped = 0, total = 0;
  for (int k = 0; k < 200; ++k) {
    const Scan scan = noisy.Sense(sim.world(), sim.robot_body(), 0);
    for (int i = 0; i < kScanBeams; ++i) {
      ++total;
      if (scan.ranges_mm[i] == 0) {
        ++dropped;
        continue;
      }
      const double e = scan.ranges_mm[i] - truth.ranges_mm[i];
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // 32200 beams: the standard error of the mean is about 0.12 mm.
  EXPECT_NEAR(mean, 0, 0.6);
  EXPECT_NEAR(sd, 20, 0.6);  // rounding to integer mm adds 1/12 mm^2 of variance
  EXPECT_NEAR(static_cast<double>(dropped) / total, 0.1, 0.01);
}

TEST(SimLaserTest, SameSeedSameNoiseOtherSeedOtherNoise) {
  const WorldSpec world = LoadWorld(kSource + "/worlds/box.yaml");
  Simulator sim(world, SimOptions());
  LaserParams params = world.robot.laser;
  params.noise_stddev_mm = 10;
  SimLaser a(params, Pose2D{100, 0, 0}, 7), b(params, Pose2D{100, 0, 0}, 7), c(params, Pose2D{100, 0, 0}, 8);
  const Scan sa = a.Sense(sim.world(), sim.robot_body(), 0);
  const Scan sb = b.Sense(sim.world(), sim.robot_body(), 0);
  const Scan sc = c.Sense(sim.world(), sim.robot_body(), 0);
  EXPECT_EQ(sa.ranges_mm, sb.ranges_mm);
  EXPECT_NE(sa.ranges_mm, sc.ranges_mm);
}

}  // namespace
}  // namespace sim
}  // namespace bayes_imitation
