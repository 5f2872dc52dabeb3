#ifndef BAYES_IMITATION_SIM_WORLD_H_
#define BAYES_IMITATION_SIM_WORLD_H_

#include <map>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/io/robot_params.h"
#include "bayes_imitation/sim/yaml_block.h"

namespace bayes_imitation {
namespace sim {

// A point in the world frame, mm (x east, y north; the arena's lower-left
// inner corner is the origin).
struct PointMm {
  double x_mm = 0.0;
  double y_mm = 0.0;
};

// A static convex obstacle: a polygon in world mm, counter-clockwise.
struct Obstacle {
  std::string name;
  std::vector<PointMm> vertices;
};

// A region from which varied start poses are drawn uniformly (seeded).
struct StartRegion {
  std::string name;
  std::pair<double, double> x_mm;
  std::pair<double, double> y_mm;
  std::pair<double, double> theta_deg;
};

// The goal configuration and how close counts as reached.
struct Goal {
  Pose2D pose;
  double position_tolerance_mm = 200.0;
  double heading_tolerance_deg = 20.0;
  // The goal only counts after the robot has driven this far (scenario 3
  // starts and ends at q0).
  double min_travel_mm = 0.0;
};

// The route a careful operator drives (optional `route:` block): a polyline
// of waypoints in world mm; a loop is a lap (wall following) that closes
// from the last waypoint back to the first. Ground truth of the experiments
// (scripted operator, lost detector, kidnap poses), never seen by a learner.
struct RouteSpec {
  bool loop = false;
  std::vector<PointMm> waypoints_mm;
  int line = 0;  // of the block in the world file, for errors about it
};

// Fixed-step physics settings.
struct PhysicsParams {
  double time_step_s = 0.01;
  int velocity_iterations = 8;
  int position_iterations = 3;
};

// Everything a world file (worlds/*.yaml) describes.
struct WorldSpec {
  std::string name;
  std::string file;
  double width_mm = 0.0;   // inner size of the arena
  double height_mm = 0.0;
  double wall_thickness_mm = 100.0;
  std::vector<Obstacle> obstacles;          // arena walls are not listed here
  std::vector<std::pair<std::string, Pose2D>> start_poses;  // file order
  std::vector<StartRegion> start_regions;
  Goal goal;
  std::optional<RouteSpec> route;  // absent: teach and evaluate cannot run here
  PhysicsParams physics;
  RobotParams robot;
};

// Reads a world file; every error (syntax, missing field, unknown key, bad
// value, a broken robot file) throws WorldError naming the file, line, field.
WorldSpec LoadWorld(const std::string& path);

// `name_or_path` is a file path if it contains '/' or ends in ".yaml";
// otherwise worlds_dir/name.yaml.
std::string ResolveWorldPath(const std::string& name_or_path, const std::string& worlds_dir);

// The four arena walls as obstacles (outside the inner rectangle).
std::vector<Obstacle> ArenaWalls(const WorldSpec& world);

// What Box2D (2.4, in metres, single precision) can hold as a polygon fixture
// without aborting in b2PolygonShape::Set: it welds vertices closer than
// 2.5 mm, drops collinear ones from its hull and asserts a positive area.
// The bounds below keep well clear of those limits.
constexpr double kMinObstacleVertexSpacingMm = 10.0;  // between any two vertices
constexpr double kMinObstacleVertexOffsetMm = 1.0;    // of a vertex from its neighbours' line
constexpr double kMinObstacleWidthMm = 10.0;          // narrowest width (walls too)
constexpr double kMinObstacleAreaMm2 = 100.0;

// Why Box2D cannot hold the counter-clockwise polygon `vertices` (3 to 8 of
// them, convex, sizes and spacing above), or "" when it can.
std::string ObstacleShapeProblem(const std::vector<PointMm>& vertices);

// A named start pose; throws WorldError listing the names if unknown.
Pose2D StartPose(const WorldSpec& world, const std::string& name);

// Whether the pose is within the goal's tolerances (travel is checked by the caller).
bool WithinGoal(const Goal& goal, const Pose2D& pose);

// Heading difference a - b wrapped to (-180, 180].
double AngleDiffDeg(double a_deg, double b_deg);

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_WORLD_H_
