#include "bayes_imitation/experiments/route.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/experiments/clearance.h"
#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

TEST(RouteTest, OpenPolylineLengthPointsAndProjection) {
  const Route route({{0, 0}, {1000, 0}, {1000, 500}}, false);
  EXPECT_DOUBLE_EQ(route.Length(), 1500.0);
  EXPECT_DOUBLE_EQ(route.PointAt(1200).x_mm, 1000.0);
  EXPECT_DOUBLE_EQ(route.PointAt(1200).y_mm, 200.0);
  EXPECT_DOUBLE_EQ(route.PointAt(-5).x_mm, 0.0);    // clamped to the start
  EXPECT_DOUBLE_EQ(route.PointAt(2000).y_mm, 500.0);  // and to the end
  const RouteProjection a = route.Project({500, 100});
  EXPECT_DOUBLE_EQ(a.s_mm, 500.0);
  EXPECT_DOUBLE_EQ(a.lateral_mm, 100.0);
  const RouteProjection b = route.Project({1100, 300});
  EXPECT_DOUBLE_EQ(b.s_mm, 1300.0);
  EXPECT_DOUBLE_EQ(b.lateral_mm, 100.0);
  ASSERT_EQ(route.CornerArcLengths().size(), 1u);
  EXPECT_DOUBLE_EQ(route.CornerArcLengths()[0], 1000.0);
  EXPECT_DOUBLE_EQ(route.DirectionAt(1200).y_mm, 1.0);
}

TEST(RouteTest, WindowedProjectionStaysOnItsLeg) {
  // A U: the point (500, 400) is nearest to the return leg (y = 500, s ~ 2000
  // .. 3000) but a robot tracked on the first leg stays there.
  const Route route({{0, 0}, {1000, 0}, {1000, 500}, {0, 500}}, false);
  EXPECT_NEAR(route.Project({500, 400}).s_mm, 2000.0, 1e-9);
  const RouteProjection near = route.ProjectNear({500, 400}, 450.0, 300.0, 300.0);
  EXPECT_NEAR(near.s_mm, 500.0, 1e-9);
  EXPECT_NEAR(near.lateral_mm, 400.0, 1e-9);
}

TEST(RouteTest, LoopUnwrapsLapAfterLap) {
  const Route route({{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}, true);
  EXPECT_DOUBLE_EQ(route.Length(), 4000.0);
  EXPECT_DOUBLE_EQ(route.PointAt(4500).x_mm, 500.0);  // second lap
  EXPECT_DOUBLE_EQ(route.PointAt(4500).y_mm, 0.0);
  // Just past the start, tracked from the end of the first lap: s grows past 4000.
  const RouteProjection p = route.ProjectNear({100, -50}, 3950.0, 600.0, 600.0);
  EXPECT_NEAR(p.s_mm, 4100.0, 1e-9);
  EXPECT_NEAR(p.lateral_mm, 50.0, 1e-9);
  ASSERT_EQ(route.CornerArcLengths().size(), 3u);
  EXPECT_DOUBLE_EQ(route.CornerArcLengths()[2], 3000.0);
}

TEST(RouteTest, TooFewWaypointsAreRejected) {
  EXPECT_THROW(Route({{0, 0}}, false), std::invalid_argument);
}

// The routes (the paper's three and our variants) start at q0, end at qf and keep the robot's footprint,
// turned along the route, at least 150 mm from every wall and obstacle.
TEST(RouteTest, PaperRoutesRunFromStartToGoalClearOfTheWorld) {
  for (const std::string name : {"scenario1", "scenario2", "scenario3", "variants/scenario1_shifted",
                                 "variants/scenario2_wide", "variants/scenario3_large", "variants/scenario2_oblique",
                                 "variants/scenario1_slalom"}) {
    SCOPED_TRACE(name);
    const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/" + name + ".yaml");
    const Route route = RouteForWorld(world);
    const Pose2D q0 = sim::StartPose(world, "q0");
    EXPECT_NEAR(route.waypoints().front().x_mm, q0.x_mm, 1.0);
    EXPECT_NEAR(route.waypoints().front().y_mm, q0.y_mm, 60.0);
    EXPECT_NEAR(route.waypoints().back().x_mm, world.goal.pose.x_mm, 1.0);
    EXPECT_NEAR(route.waypoints().back().y_mm, world.goal.pose.y_mm, 1.0);
    EXPECT_EQ(route.loop(), name.find("scenario3") != std::string::npos);
    const ClearanceMap clearance(world);
    for (double s = 0; s <= route.Length(); s += 25.0) {
      const sim::PointMm p = route.PointAt(s), d = route.DirectionAt(s);
      const Pose2D pose{p.x_mm, p.y_mm, std::atan2(d.y_mm, d.x_mm) * 180.0 / M_PI};
      ASSERT_GE(clearance.FootprintClearanceMm(pose), 150.0) << "at s=" << s;
    }
  }
  // A world without a route block: an error naming the file and the field.
  sim::WorldSpec box = sim::LoadWorld(kSource + "/worlds/box.yaml");
  try {
    RouteForWorld(box);
    FAIL() << "expected WorldError";
  } catch (const sim::WorldError& e) {
    EXPECT_EQ(e.file(), box.file);
    EXPECT_EQ(e.field(), "route");
    EXPECT_NE(std::string(e.what()).find("has no route"), std::string::npos) << e.what();
  }
}

TEST(ClearanceTest, FootprintGapsByHand) {
  const sim::WorldSpec world = sim::LoadWorld(kSource + "/worlds/scenario1.yaml");
  const ClearanceMap clearance(world);
  // 300 x 300 footprint at q0 (400, 1700): 250 mm to the west and north walls.
  EXPECT_NEAR(clearance.FootprintClearanceMm({400, 1700, -90}), 250.0, 1e-6);
  // Turned 45 degrees its corners reach 150 sqrt(2) = 212.13 mm out.
  EXPECT_NEAR(clearance.FootprintClearanceMm({400, 1700, 45}), 400.0 - 150.0 * std::sqrt(2.0), 1e-6);
  // Overlapping the west wall.
  EXPECT_EQ(clearance.FootprintClearanceMm({100, 1000, 0}), 0.0);
  // 100 mm west of the first obstacle (x from 1500): gap 100 mm.
  EXPECT_NEAR(clearance.FootprintClearanceMm({1250, 1500, 0}), 100.0, 1e-6);
  EXPECT_DOUBLE_EQ(clearance.DistanceToArenaWallMm({300, 1000}), 300.0);
  EXPECT_DOUBLE_EQ(clearance.DistanceToArenaWallMm({2500, 1900}), 200.0);
}

}  // namespace
}  // namespace experiments
}  // namespace bayes_imitation
