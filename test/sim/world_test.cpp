#include "bayes_imitation/sim/world.h"

#include <string>
#include <vector>

#include <box2d/box2d.h>

#include <gtest/gtest.h>

#include "bayes_imitation/sim/simulator.h"

namespace bayes_imitation {
namespace sim {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

TEST(WorldTest, LoadsScenario1AsThePaperDescribesIt) {
  const WorldSpec world = LoadWorld(kSource + "/worlds/scenario1.yaml");
  EXPECT_EQ(world.name, "scenario1");
  EXPECT_EQ(world.width_mm, 5100);  // paper: 5100 x 2100 mm^2
  EXPECT_EQ(world.height_mm, 2100);
  EXPECT_EQ(world.obstacles.size(), 2u);
  const Pose2D q0 = StartPose(world, "q0");
  // Upper-left corner heading south; qf lower-right heading south.
  EXPECT_LT(q0.x_mm, world.width_mm / 4);
  EXPECT_GT(q0.y_mm, world.height_mm / 2);
  EXPECT_EQ(q0.theta_deg, -90);
  EXPECT_GT(world.goal.pose.x_mm, 3 * world.width_mm / 4);
  EXPECT_LT(world.goal.pose.y_mm, world.height_mm / 2);
  EXPECT_EQ(world.goal.pose.theta_deg, -90);
  EXPECT_EQ(world.robot.length_mm, 300);
  EXPECT_EQ(world.robot.max_trans_mm_s, 1000);
  EXPECT_EQ(world.physics.time_step_s, 0.01);
  ASSERT_EQ(world.start_regions.size(), 1u);
  // Box obstacle: four corners, counter-clockwise, centred at (1700, 1500).
  const Obstacle& first = world.obstacles[0];
  ASSERT_EQ(first.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(first.vertices[0].x_mm, 1500);
  EXPECT_DOUBLE_EQ(first.vertices[0].y_mm, 900);
  EXPECT_DOUBLE_EQ(first.vertices[2].x_mm, 1900);
  EXPECT_DOUBLE_EQ(first.vertices[2].y_mm, 2100);
}

TEST(WorldTest, LoadsScenario2And3) {
  const WorldSpec two = LoadWorld(kSource + "/worlds/scenario2.yaml");
  EXPECT_EQ(two.obstacles.size(), 1u);
  EXPECT_EQ(StartPose(two, "q0").theta_deg, 0);     // heading east
  EXPECT_EQ(two.goal.pose.theta_deg, 90);           // heading north
  const WorldSpec three = LoadWorld(kSource + "/worlds/scenario3.yaml");
  EXPECT_TRUE(three.obstacles.empty());
  const Pose2D q0 = StartPose(three, "q0");
  EXPECT_EQ(q0.x_mm, three.goal.pose.x_mm);  // starts and ends at q0
  EXPECT_EQ(q0.y_mm, three.goal.pose.y_mm);
  EXPECT_GT(three.goal.min_travel_mm, 0);
}

TEST(WorldTest, RobotMayBeInline) {
  const std::string file = kSource + "/test/sim/worlds/inline_robot.yaml";
  const WorldSpec world = LoadWorld(file);
  EXPECT_EQ(world.robot.name, "small");
  EXPECT_EQ(world.robot.length_mm, 400);
  EXPECT_EQ(world.robot.width_mm, 200);
  EXPECT_EQ(world.robot.max_trans_mm_s, 500);
  EXPECT_EQ(world.robot.file, file);
  EXPECT_EQ(world.robot.urdf, kSource + "/test/sim/worlds/../../../urdf/p3dx.urdf");
  // The simulator uses it: 500 mm/s is the cap.
  Simulator sim(world, SimOptions());
  sim.SetVel(2000);
  sim.StepFor(3.0);
  EXPECT_NEAR(sim.GetVel(), 500, 1e-3);
}

TEST(WorldTest, ResolvesNamesAndPaths) {
  EXPECT_EQ(ResolveWorldPath("scenario1", "/w"), "/w/scenario1.yaml");
  EXPECT_EQ(ResolveWorldPath("my/world.yaml", "/w"), "my/world.yaml");
  EXPECT_EQ(ResolveWorldPath("x.yaml", "/w"), "x.yaml");
}

TEST(WorldTest, UnknownStartPoseNamesTheChoices) {
  const WorldSpec world = LoadWorld(kSource + "/worlds/scenario1.yaml");
  try {
    StartPose(world, "nowhere");
    FAIL() << "expected WorldError";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("have: q0"), std::string::npos) << e.what();
  }
}

TEST(WorldTest, GoalToleranceAndAngleWrap) {
  Goal goal;
  goal.pose = Pose2D{1000, 1000, 170};
  goal.position_tolerance_mm = 100;
  goal.heading_tolerance_deg = 20;
  EXPECT_TRUE(WithinGoal(goal, Pose2D{1060, 1080, -175}));   // 100 mm away, 15 deg across +-180
  EXPECT_FALSE(WithinGoal(goal, Pose2D{1061, 1080, 170}));   // 100.6 mm away
  EXPECT_FALSE(WithinGoal(goal, Pose2D{1000, 1000, -169}));  // 21 deg
  EXPECT_DOUBLE_EQ(AngleDiffDeg(-170, 170), 20);
  EXPECT_DOUBLE_EQ(AngleDiffDeg(170, -170), -20);
  EXPECT_DOUBLE_EQ(AngleDiffDeg(540, 0), 180);
}

struct InvalidCase {
  const char* file;
  const char* expected;  // substring of what(): "FILE:LINE: FIELD: message"
};

class InvalidWorldTest : public ::testing::TestWithParam<InvalidCase> {};

TEST_P(InvalidWorldTest, NamesFileLineAndField) {
  const std::string path = kSource + "/test/sim/invalid_worlds/" + GetParam().file;
  try {
    LoadWorld(path);
    FAIL() << "expected WorldError for " << path;
  } catch (const WorldError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
    EXPECT_NE(what.find(GetParam().expected), std::string::npos) << what;
  }
}

// Line numbers are those of the broken lines in the fixtures (1-based).
INSTANTIATE_TEST_SUITE_P(
    Fixtures, InvalidWorldTest,
    ::testing::Values(
        InvalidCase{"unknown_top_key.yaml", ":10: colour: unknown key"},
        InvalidCase{"unknown_nested_key.yaml", ":8: goal.pose.z_mm: unknown key"},
        InvalidCase{"missing_goal.yaml", ":1: goal: missing"},
        InvalidCase{"missing_tolerance.yaml", ":7: goal.heading_tolerance_deg: missing"},
        InvalidCase{"bad_number.yaml", ":4: arena.width_mm: expected a number, got 'wide'"},
        InvalidCase{"obstacle_outside.yaml", ":6: obstacles[0].box: obstacle 'too_far' leaves the arena"},
        InvalidCase{"concave_polygon.yaml", ":6: obstacles[0].polygon_mm: obstacle 'arrow': polygon must be convex"},
        InvalidCase{"box_and_polygon.yaml", ":5: obstacles[0].box: give exactly one of box or polygon_mm"},
        InvalidCase{"missing_robot_file.yaml", ":2: robot: robot file: "},
        InvalidCase{"syntax_error.yaml", ": (syntax): "},
        InvalidCase{"reversed_range.yaml", ":9: start_regions[0].y_mm: min must not exceed max"},
        InvalidCase{"bad_time_step.yaml", ":11: physics.time_step_s: laser period 1/10 s is not a multiple"},
        InvalidCase{"inline_robot_unknown_key.yaml", ":5: robot.footprint.height_mm: unknown key"},
        InvalidCase{"tolerance_out_of_range.yaml", ":9: goal.heading_tolerance_deg: must be in [0, 180], got 270"},
        // Shapes Box2D aborts on (issue 15): each names the obstacle and the rule.
        InvalidCase{"thin_box.yaml", ":7: obstacles[0].box.size_mm: obstacle 'sliver' is 1 x 400 mm, "
                                     "Box2D needs sides of at least 10 mm"},
        InvalidCase{"tiny_triangle.yaml", ":7: obstacles[0].polygon_mm: obstacle 'crumb': vertices 0 and 1 are 2 mm "
                                          "apart, Box2D needs at least 10 mm"},
        InvalidCase{"collinear_sliver.yaml", ":7: obstacles[0].polygon_mm: obstacle 'needle': polygon must be convex "
                                             "with no near-collinear vertex: vertex 0 is 2e-05 mm off"},
        InvalidCase{"close_vertices.yaml", ":7: obstacles[0].polygon_mm: obstacle 'notch': vertices 1 and 2 are 1.12 mm "
                                           "apart"},
        InvalidCase{"collinear_vertex.yaml", ":7: obstacles[0].polygon_mm: obstacle 'flat': polygon must be convex "
                                             "with no near-collinear vertex: vertex 1 is 0.0001 mm off"},
        InvalidCase{"thin_wall.yaml", ":4: arena.wall_thickness_mm: must be in [10, 10000], got 1"},
        InvalidCase{"goal_in_obstacle.yaml", ":11: goal.pose.x_mm: goal (4700, 450) mm is inside obstacle 'block'"},
        InvalidCase{"duplicate_key.yaml", ":10: (yaml): duplicate key 'position_tolerance_mm'"},
        InvalidCase{"alias.yaml", ":6: (yaml): an anchor"},
        InvalidCase{"", ":0: (file): is a directory, not a file"},
        InvalidCase{"goal_outside.yaml", ":11: goal.pose.x_mm: goal (6000, 450) mm is outside the arena"},
        // The optional route block (issue 17): its lines 14-16 in every fixture.
        InvalidCase{"route_one_waypoint.yaml", ":16: route.waypoints_mm: needs at least two waypoints"},
        InvalidCase{"route_missing_loop.yaml", ":15: route.loop: missing"},
        InvalidCase{"route_bad_loop.yaml", ":15: route.loop: expected true or false, got 'yes'"},
        InvalidCase{"route_outside.yaml", ":16: route.waypoints_mm[1]: (5200, 450) mm is outside the arena"},
        InvalidCase{"route_in_obstacle.yaml", ":16: route.waypoints_mm[1]: (2500, 1000) mm is inside obstacle 'block'"},
        InvalidCase{"route_bad_point.yaml", ":16: route.waypoints_mm[1]: expected [x_mm, y_mm]"},
        InvalidCase{"route_unknown_key.yaml", ": route.waypoints_mm: missing"}));

// The route comes from the world file: scenario2's block as written there,
// scenario3's a lap, and a world without the block has none.
TEST(WorldTest, ReadsTheRouteBlock) {
  const WorldSpec s2 = LoadWorld(kSource + "/worlds/scenario2.yaml");
  ASSERT_TRUE(s2.route.has_value());
  EXPECT_FALSE(s2.route->loop);
  ASSERT_EQ(s2.route->waypoints_mm.size(), 3u);
  EXPECT_EQ(s2.route->waypoints_mm[0].x_mm, 450);
  EXPECT_EQ(s2.route->waypoints_mm[0].y_mm, 400);
  EXPECT_EQ(s2.route->waypoints_mm[1].x_mm, 4700);
  EXPECT_EQ(s2.route->waypoints_mm[1].y_mm, 375);
  EXPECT_EQ(s2.route->waypoints_mm[2].x_mm, 4700);
  EXPECT_EQ(s2.route->waypoints_mm[2].y_mm, 1650);
  const WorldSpec s3 = LoadWorld(kSource + "/worlds/scenario3.yaml");
  ASSERT_TRUE(s3.route.has_value());
  EXPECT_TRUE(s3.route->loop);
  EXPECT_EQ(s3.route->waypoints_mm.size(), 5u);
  EXPECT_FALSE(LoadWorld(kSource + "/worlds/box.yaml").route.has_value());
}

// One error type: a world error is the core's FileLineError with its parts.
TEST(WorldTest, WorldErrorIsAFileLineError) {
  const std::string path = kSource + "/test/sim/invalid_worlds/route_bad_loop.yaml";
  try {
    LoadWorld(path);
    FAIL() << "expected an error";
  } catch (const FileLineError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 15);
    EXPECT_EQ(e.field(), "route.loop");
    EXPECT_EQ(e.message(), "expected true or false, got 'yes'");
  }
}

// Every obstacle the loader accepts must be one Box2D holds as it is: its
// hull keeps every vertex (b2PolygonShape::Set aborts the process otherwise).
TEST(WorldTest, ShapesNearTheLimitsBuildAndStepInBox2D) {
  const WorldSpec world = LoadWorld(kSource + "/test/sim/worlds/near_limit_shapes.yaml");
  ASSERT_EQ(world.obstacles.size(), 3u);
  for (const Obstacle& obstacle : world.obstacles) {
    std::vector<b2Vec2> points;
    for (const PointMm& p : obstacle.vertices) {
      points.emplace_back(static_cast<float>(p.x_mm / 1000), static_cast<float>(p.y_mm / 1000));
    }
    b2PolygonShape shape;
    shape.Set(points.data(), static_cast<int32>(points.size()));
    EXPECT_EQ(shape.m_count, static_cast<int32>(points.size())) << obstacle.name;
  }
  Simulator sim(world, SimOptions());
  sim.StepFor(1.0);
  SUCCEED();
}

// The rules themselves, on shapes worked out by hand (counter-clockwise).
TEST(WorldTest, ObstacleShapeRules) {
  EXPECT_EQ(ObstacleShapeProblem({{0, 0}, {10, 0}, {10, 10}, {0, 10}}), "");
  // Vertices far apart, but 9.9 mm from the long edge to the apex.
  EXPECT_NE(ObstacleShapeProblem({{0, 0}, {400, 0}, {200, 9.9}}).find("is 9.9 mm thin at its narrowest"),
            std::string::npos);
  // Equilateral, side 12 mm: heights 10.39 mm, so only the area (62.35 mm^2) fails.
  EXPECT_NE(ObstacleShapeProblem({{0, 0}, {12, 0}, {6, 10.392}}).find("area of 62.4 mm^2"), std::string::npos);
  EXPECT_NE(ObstacleShapeProblem({{0, 0}, {1, 0}}).find("needs 3 to 8 vertices, has 2"), std::string::npos);
  // A 1 m triangle 0.5 mm high: far apart vertices, but a sliver.
  EXPECT_NE(ObstacleShapeProblem({{0, 0}, {1000, 0}, {500, 0.5}}).find("near-collinear vertex"), std::string::npos);
  // Clockwise input is the caller's to reverse; a reflex vertex is concave.
  EXPECT_NE(ObstacleShapeProblem({{0, 0}, {100, 0}, {50, 20}, {100, 100}, {0, 100}}).find("vertex 2 turns inward"),
            std::string::npos);
}

TEST(InvalidWorldTest, MissingFileIsAnError) {
  EXPECT_THROW(LoadWorld(kSource + "/test/sim/invalid_worlds/does_not_exist.yaml"), WorldError);
}

TEST(InvalidWorldTest, StartInsideAnObstacleIsRefusedBySimulator) {
  const WorldSpec world = LoadWorld(kSource + "/test/sim/invalid_worlds/start_in_obstacle.yaml");
  try {
    Simulator sim(world, SimOptions());
    FAIL() << "expected WorldError";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("start_poses.q0: robot footprint overlaps"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sim
}  // namespace bayes_imitation
