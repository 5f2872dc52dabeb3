// ClearanceMap: the footprint's gap to walls and obstacles, against hand
// calculations and against a brute-force computation (every vertex against
// every edge with std::hypot, no pruning) that must give the same bits.
#include "bayes_imitation/experiments/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace experiments {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

double SegmentDistance(const sim::PointMm& p, const sim::PointMm& a, const sim::PointMm& b) {
  const double dx = b.x_mm - a.x_mm, dy = b.y_mm - a.y_mm;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x_mm - a.x_mm) * dx + (p.y_mm - a.y_mm) * dy) / len2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(p.x_mm - (a.x_mm + t * dx), p.y_mm - (a.y_mm + t * dy));
}

bool InsideConvex(const sim::PointMm& p, const std::vector<sim::PointMm>& poly) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const sim::PointMm& a = poly[i];
    const sim::PointMm& b = poly[(i + 1) % poly.size()];
    if ((b.x_mm - a.x_mm) * (p.y_mm - a.y_mm) - (b.y_mm - a.y_mm) * (p.x_mm - a.x_mm) < 0) return false;
  }
  return true;
}

double BruteForce(const sim::WorldSpec& world, const Pose2D& pose) {
  const double c = std::cos(pose.theta_deg * M_PI / 180.0), s = std::sin(pose.theta_deg * M_PI / 180.0);
  const double hl = world.robot.length_mm / 2, hw = world.robot.width_mm / 2;
  std::vector<sim::PointMm> footprint;
  for (const auto& [fx, fy] : {std::pair<double, double>{hl, -hw}, {hl, hw}, {-hl, hw}, {-hl, -hw}}) {
    footprint.push_back({pose.x_mm + c * fx - s * fy, pose.y_mm + s * fx + c * fy});
  }
  std::vector<std::vector<sim::PointMm>> polygons;
  for (const auto& o : world.obstacles) polygons.push_back(o.vertices);
  for (const auto& o : sim::ArenaWalls(world)) polygons.push_back(o.vertices);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& poly : polygons) {
    for (const auto& p : footprint) {
      if (InsideConvex(p, poly)) best = 0.0;
    }
    for (const auto& p : poly) {
      if (InsideConvex(p, footprint)) best = 0.0;
    }
    for (size_t i = 0; i < poly.size(); ++i) {
      for (const auto& p : footprint) best = std::min(best, SegmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
    }
    for (size_t i = 0; i < footprint.size(); ++i) {
      for (const auto& p : poly) best = std::min(best, SegmentDistance(p, footprint[i], footprint[(i + 1) % 4]));
    }
  }
  return best;
}

// box.yaml: a 4000 x 3000 mm arena without obstacles.
TEST(ClearanceMapTest, HandComputedGapsInTheBox) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/box.yaml");
  const ClearanceMap map(world);
  const double hl = world.robot.length_mm / 2, hw = world.robot.width_mm / 2;
  // Facing east at (3000, 1500): the front is 4000 - 3000 - hl from the east wall.
  EXPECT_NEAR(map.FootprintClearanceMm(Pose2D{3000, 1500, 0}), 1000 - hl, 1e-9);
  // Facing north near the south wall: the back edge, hl behind the centre.
  EXPECT_NEAR(map.FootprintClearanceMm(Pose2D{2000, 400, 90}), 400 - hl, 1e-9);
  // Facing east near the south wall: the long side, hw.
  EXPECT_NEAR(map.FootprintClearanceMm(Pose2D{2000, 400, 0}), 400 - hw, 1e-9);
  // Turned 45 deg in the south-west corner: the nearest corner of the footprint.
  const double corner = std::hypot(hl, hw) * std::sin(M_PI / 4 + std::atan2(hw, hl));
  EXPECT_NEAR(map.FootprintClearanceMm(Pose2D{800, 800, 45}), 800 - corner, 1e-9);
  // Overlapping a wall: 0.
  EXPECT_EQ(map.FootprintClearanceMm(Pose2D{50, 1500, 0}), 0.0);
  EXPECT_EQ(map.DistanceToArenaWallMm({300, 2900}), 100.0);
}

TEST(ClearanceMapTest, SameBitsAsTheBruteForceOnRandomPoses) {
  std::mt19937_64 rng(3);
  for (const char* name : {"scenario1", "scenario2", "scenario3", "box"}) {
    const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/" + name + ".yaml");
    const ClearanceMap map(world);
    std::uniform_real_distribution<double> x(-200, world.width_mm + 200), y(-200, world.height_mm + 200),
        theta(-180, 180);
    int zero = 0;
    for (int i = 0; i < 20000; ++i) {
      const Pose2D pose{x(rng), y(rng), theta(rng)};
      const double expected = BruteForce(world, pose);
      ASSERT_EQ(map.FootprintClearanceMm(pose), expected) << name << " " << pose.x_mm << "," << pose.y_mm;
      zero += expected == 0.0;
    }
    EXPECT_GT(zero, 100) << name;  // overlaps are exercised too
  }
}

}  // namespace
}  // namespace experiments
}  // namespace bayes_imitation
