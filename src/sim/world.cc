#include "bayes_imitation/sim/world.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace bayes_imitation {
namespace sim {
namespace {

constexpr int kMaxPolygonVertices = 8;  // Box2D's b2_maxPolygonVertices
// A rotated 10 mm box has sides of 9.999999999999998 mm: not below the bound.
constexpr double kRoundingSlack = 1e-9;

std::string FolderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

Pose2D ReadPose(const YamlBlock& block) {
  Pose2D pose;
  pose.x_mm = block.Double("x_mm");
  pose.y_mm = block.Double("y_mm");
  pose.theta_deg = block.Double("theta_deg", -360.0, 360.0);
  block.Finish();
  return pose;
}

PointMm ReadPoint(const YamlBlock& parent, const std::string& field, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 2) parent.Fail(node, field, "expected [x_mm, y_mm]");
  try {
    return PointMm{node[0].as<double>(), node[1].as<double>()};
  } catch (const YAML::Exception&) {
    parent.Fail(node, field, "expected two numbers");
  }
}

// Twice the signed area; positive for counter-clockwise.
double SignedArea2(const std::vector<PointMm>& v) {
  double sum = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const PointMm& a = v[i];
    const PointMm& b = v[(i + 1) % v.size()];
    sum += a.x_mm * b.y_mm - b.x_mm * a.y_mm;
  }
  return sum;
}

double Distance(const PointMm& a, const PointMm& b) { return std::hypot(a.x_mm - b.x_mm, a.y_mm - b.y_mm); }

// Signed distance of p from the line a->b (positive on the left).
double OffsetFromLine(const PointMm& a, const PointMm& b, const PointMm& p) {
  const double cross = (b.x_mm - a.x_mm) * (p.y_mm - a.y_mm) - (b.y_mm - a.y_mm) * (p.x_mm - a.x_mm);
  return cross / Distance(a, b);
}

std::string FormatMm(double value) {
  std::ostringstream out;
  // Three significant digits, but whole millimetres of large values.
  const int digits = std::abs(value) >= 1.0 ? static_cast<int>(std::floor(std::log10(std::abs(value)))) + 1 : 1;
  out << std::setprecision(std::max(3, digits)) << value;
  return out.str();
}

Obstacle ReadObstacle(const YamlBlock& block) {
  Obstacle obstacle;
  obstacle.name = block.String("name");
  const bool has_box = block.Has("box");
  const bool has_polygon = block.Has("polygon_mm");
  if (has_box == has_polygon) {
    block.Fail(block.node(), block.FieldName("box"), "give exactly one of box or polygon_mm");
  }
  if (has_box) {
    const YamlBlock box = block.Child("box");
    box.Sequence("center_mm", false);  // reports a missing key, marks it read
    const auto center = ReadPoint(box, box.FieldName("center_mm"), box.node()["center_mm"]);
    box.Sequence("size_mm", false);
    const YAML::Node size_node = box.node()["size_mm"];
    const auto size = ReadPoint(box, box.FieldName("size_mm"), size_node);
    if (size.x_mm <= 0 || size.y_mm <= 0) {
      box.Fail(size_node, box.FieldName("size_mm"), "sizes must be positive");
    }
    if (std::min(size.x_mm, size.y_mm) < kMinObstacleWidthMm) {
      box.Fail(size_node, box.FieldName("size_mm"),
               "obstacle '" + obstacle.name + "' is " + FormatMm(size.x_mm) + " x " + FormatMm(size.y_mm) +
                   " mm, Box2D needs sides of at least " + FormatMm(kMinObstacleWidthMm) + " mm");
    }
    const double theta = box.DoubleOr("theta_deg", 0.0, -360.0, 360.0) * M_PI / 180.0;
    box.Finish();
    const double c = std::cos(theta), s = std::sin(theta);
    const double hx = size.x_mm / 2, hy = size.y_mm / 2;
    for (const auto& corner : {PointMm{-hx, -hy}, PointMm{hx, -hy}, PointMm{hx, hy}, PointMm{-hx, hy}}) {
      obstacle.vertices.push_back({center.x_mm + c * corner.x_mm - s * corner.y_mm,
                                   center.y_mm + s * corner.x_mm + c * corner.y_mm});
    }
  } else {
    const auto nodes = block.Sequence("polygon_mm", false);
    const std::string field = block.FieldName("polygon_mm");
    if (nodes.size() < 3 || nodes.size() > kMaxPolygonVertices) {
      block.Fail(block.node()["polygon_mm"], field,
                 "needs 3 to " + std::to_string(kMaxPolygonVertices) + " vertices");
    }
    for (size_t i = 0; i < nodes.size(); ++i) {
      obstacle.vertices.push_back(ReadPoint(block, field + "[" + std::to_string(i) + "]", nodes[i]));
    }
    if (SignedArea2(obstacle.vertices) < 0) {
      obstacle.vertices.assign(obstacle.vertices.rbegin(), obstacle.vertices.rend());
    }
  }
  const std::string problem = ObstacleShapeProblem(obstacle.vertices);
  if (!problem.empty()) {
    const std::string key = has_box ? "box" : "polygon_mm";
    block.Fail(block.node()[key], block.FieldName(key), "obstacle '" + obstacle.name + "': " + problem);
  }
  block.Finish();
  return obstacle;
}

// Whether p lies inside or on the convex counter-clockwise polygon v.
bool InsideConvex(const std::vector<PointMm>& v, const PointMm& p) {
  for (size_t i = 0; i < v.size(); ++i) {
    const PointMm& a = v[i];
    const PointMm& b = v[(i + 1) % v.size()];
    if ((b.x_mm - a.x_mm) * (p.y_mm - a.y_mm) - (b.y_mm - a.y_mm) * (p.x_mm - a.x_mm) < 0.0) return false;
  }
  return true;
}

// The optional route block: loop, then at least two waypoints inside the
// arena and outside every obstacle, with a positive length.
RouteSpec ReadRoute(const YamlBlock& block, const WorldSpec& world) {
  RouteSpec route;
  route.line = block.node().Mark().line + 1;
  route.loop = block.Bool("loop");
  const auto nodes = block.Sequence("waypoints_mm", false);
  const std::string field = block.FieldName("waypoints_mm");
  if (nodes.size() < 2) block.Fail(block.node()["waypoints_mm"], field, "needs at least two waypoints");
  double length = 0.0;
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const PointMm p = ReadPoint(block, at, nodes[i]);
    if (!std::isfinite(p.x_mm) || !std::isfinite(p.y_mm)) block.Fail(nodes[i], at, "must be finite");
    if (p.x_mm < 0 || p.x_mm > world.width_mm || p.y_mm < 0 || p.y_mm > world.height_mm) {
      block.Fail(nodes[i], at, "(" + FormatMm(p.x_mm) + ", " + FormatMm(p.y_mm) + ") mm is outside the arena");
    }
    for (const Obstacle& obstacle : world.obstacles) {
      if (InsideConvex(obstacle.vertices, p)) {
        block.Fail(nodes[i], at, "(" + FormatMm(p.x_mm) + ", " + FormatMm(p.y_mm) + ") mm is inside obstacle '" +
                                     obstacle.name + "'");
      }
    }
    if (!route.waypoints_mm.empty()) length += Distance(route.waypoints_mm.back(), p);
    route.waypoints_mm.push_back(p);
  }
  if (!(length > 0)) block.Fail(block.node()["waypoints_mm"], field, "the waypoints must not all coincide");
  block.Finish();
  return route;
}

}  // namespace

std::string ObstacleShapeProblem(const std::vector<PointMm>& v) {
  const size_t n = v.size();
  if (n < 3 || n > static_cast<size_t>(kMaxPolygonVertices)) {
    return "needs 3 to " + std::to_string(kMaxPolygonVertices) + " vertices, has " + std::to_string(n);
  }
  for (const PointMm& p : v) {
    if (!std::isfinite(p.x_mm) || !std::isfinite(p.y_mm)) return "a vertex is not finite";
  }
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const double d = Distance(v[i], v[j]);
      if (d < kMinObstacleVertexSpacingMm * (1.0 - kRoundingSlack)) {
        return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " are " + FormatMm(d) +
               " mm apart, Box2D needs at least " + FormatMm(kMinObstacleVertexSpacingMm) +
               " mm (it welds closer vertices)";
      }
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const double offset = OffsetFromLine(v[(i + n - 1) % n], v[(i + 1) % n], v[i]);
    // v is counter-clockwise: a convex vertex lies right of prev -> next.
    if (offset > 0.0) return "polygon must be convex (split it): vertex " + std::to_string(i) + " turns inward";
    if (-offset < kMinObstacleVertexOffsetMm) {
      return "polygon must be convex with no near-collinear vertex: vertex " + std::to_string(i) + " is " +
             FormatMm(-offset) + " mm off the line of its neighbours, Box2D needs at least " +
             FormatMm(kMinObstacleVertexOffsetMm) + " mm (drop the vertex)";
    }
  }
  double width = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    double farthest = 0.0;
    for (size_t j = 0; j < n; ++j) farthest = std::max(farthest, OffsetFromLine(v[i], v[(i + 1) % n], v[j]));
    width = std::min(width, farthest);
  }
  if (width < kMinObstacleWidthMm * (1.0 - kRoundingSlack)) {
    return "is " + FormatMm(width) + " mm thin at its narrowest, Box2D needs at least " +
           FormatMm(kMinObstacleWidthMm) + " mm";
  }
  const double area = SignedArea2(v) / 2.0;
  if (area < kMinObstacleAreaMm2 * (1.0 - kRoundingSlack)) {
    return "has an area of " + FormatMm(area) + " mm^2, Box2D needs at least " + FormatMm(kMinObstacleAreaMm2) +
           " mm^2";
  }
  return "";
}

double AngleDiffDeg(double a_deg, double b_deg) {
  double d = std::fmod(a_deg - b_deg, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

bool WithinGoal(const Goal& goal, const Pose2D& pose) {
  return std::hypot(pose.x_mm - goal.pose.x_mm, pose.y_mm - goal.pose.y_mm) <=
             goal.position_tolerance_mm &&
         std::abs(AngleDiffDeg(pose.theta_deg, goal.pose.theta_deg)) <= goal.heading_tolerance_deg;
}

std::string ResolveWorldPath(const std::string& name_or_path, const std::string& worlds_dir) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 5 &&
                        name_or_path.compare(name_or_path.size() - 5, 5, ".yaml") == 0);
  return is_path ? name_or_path : worlds_dir + "/" + name_or_path + ".yaml";
}

WorldSpec LoadWorld(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlBlock top(root, path, "");
  WorldSpec world;
  world.file = path;
  world.name = top.String("name");

  // The robot: a robot file (relative to this file), or the same block inline.
  if (top.Has("robot") && top.node()["robot"].IsMap()) {
    try {
      world.robot = ParseRobotParams(top.Raw("robot"), path, "robot");
    } catch (const RobotParamsError& e) {
      throw WorldError(e.file(), e.line(), e.field(), e.message());
    }
  } else {
    const std::string robot_file = top.String("robot");
    const std::string robot_path =
        robot_file[0] == '/' ? robot_file : FolderOf(path) + "/" + robot_file;
    try {
      world.robot = LoadRobotParams(robot_path);
    } catch (const RobotParamsError& e) {
      top.Fail("robot", std::string("robot file: ") + e.what());
    }
  }

  const YamlBlock arena = top.Child("arena");
  world.width_mm = arena.Double("width_mm", 500.0, 1e6);
  world.height_mm = arena.Double("height_mm", 500.0, 1e6);
  // Walls are Box2D boxes too: no thinner than an obstacle may be.
  world.wall_thickness_mm = arena.DoubleOr("wall_thickness_mm", 100.0, kMinObstacleWidthMm, 10000.0);
  arena.Finish();

  const auto inside = [&](double x, double y) {
    return x >= 0 && x <= world.width_mm && y >= 0 && y <= world.height_mm;
  };

  const auto obstacles = top.Sequence("obstacles", true);
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const YamlBlock block = ElementBlock(top, "obstacles", static_cast<int>(i), obstacles[i]);
    Obstacle obstacle = ReadObstacle(block);
    for (const PointMm& p : obstacle.vertices) {
      if (!inside(p.x_mm, p.y_mm)) {
        const std::string key = block.Has("box") ? "box" : "polygon_mm";
        block.Fail(block.node()[key], block.FieldName(key),
                   "obstacle '" + obstacle.name + "' leaves the arena");
      }
    }
    world.obstacles.push_back(std::move(obstacle));
  }

  const YamlBlock starts = top.Child("start_poses");
  for (const std::string& name : starts.Keys()) {
    const YamlBlock block = starts.Child(name);
    const Pose2D pose = ReadPose(block);
    if (!inside(pose.x_mm, pose.y_mm)) block.Fail(block.node(), block.FieldName("x_mm"), "outside the arena");
    world.start_poses.emplace_back(name, pose);
  }
  if (world.start_poses.empty()) starts.Fail(starts.node(), "start_poses", "needs at least one pose");
  starts.Finish();

  const auto regions = top.Sequence("start_regions", true);
  for (size_t i = 0; i < regions.size(); ++i) {
    const YamlBlock block = ElementBlock(top, "start_regions", static_cast<int>(i), regions[i]);
    StartRegion region;
    region.name = block.String("name");
    region.x_mm = block.Range("x_mm");
    region.y_mm = block.Range("y_mm");
    region.theta_deg = block.Range("theta_deg");
    if (!inside(region.x_mm.first, region.y_mm.first) || !inside(region.x_mm.second, region.y_mm.second)) {
      block.Fail(block.node()["x_mm"], block.FieldName("x_mm"), "region leaves the arena");
    }
    block.Finish();
    world.start_regions.push_back(region);
  }

  const YamlBlock goal = top.Child("goal");
  world.goal.pose = ReadPose(goal.Child("pose"));
  world.goal.position_tolerance_mm = goal.Double("position_tolerance_mm", 1.0, 1e5);
  world.goal.heading_tolerance_deg = goal.Double("heading_tolerance_deg", 0.0, 180.0);
  world.goal.min_travel_mm = goal.DoubleOr("min_travel_mm", 0.0, 0.0, 1e7);
  {
    const YamlBlock pose_block = goal.Child("pose");
    const PointMm at{world.goal.pose.x_mm, world.goal.pose.y_mm};
    if (!inside(at.x_mm, at.y_mm)) {
      pose_block.Fail(pose_block.node(), pose_block.FieldName("x_mm"),
                      "goal (" + FormatMm(at.x_mm) + ", " + FormatMm(at.y_mm) + ") mm is outside the arena");
    }
    for (const Obstacle& obstacle : world.obstacles) {
      if (InsideConvex(obstacle.vertices, at)) {
        pose_block.Fail(pose_block.node(), pose_block.FieldName("x_mm"),
                        "goal (" + FormatMm(at.x_mm) + ", " + FormatMm(at.y_mm) + ") mm is inside obstacle '" +
                            obstacle.name + "'");
      }
    }
  }
  goal.Finish();

  if (top.Has("route")) world.route = ReadRoute(top.Child("route"), world);

  if (top.Has("physics")) {
    const YamlBlock physics = top.Child("physics");
    world.physics.time_step_s = physics.DoubleOr("time_step_s", 0.01, 1e-4, 0.1);
    world.physics.velocity_iterations =
        physics.Has("velocity_iterations") ? physics.Int("velocity_iterations", 1, 100) : 8;
    world.physics.position_iterations =
        physics.Has("position_iterations") ? physics.Int("position_iterations", 1, 100) : 3;
    physics.Finish();
  }
  // The laser fires every N physics steps, so its period must be a multiple.
  const double steps_per_scan = 1.0 / (world.robot.laser.rate_hz * world.physics.time_step_s);
  if (std::abs(steps_per_scan - std::round(steps_per_scan)) > 1e-6) {
    std::ostringstream message;
    message << "laser period 1/" << world.robot.laser.rate_hz
            << " s is not a multiple of the time step " << world.physics.time_step_s << " s";
    const bool explicit_step = top.Has("physics") && top.node()["physics"]["time_step_s"];
    top.Fail(explicit_step ? top.node()["physics"]["time_step_s"] : top.node()["robot"],
             "physics.time_step_s", message.str());
  }
  top.Finish();
  return world;
}

std::vector<Obstacle> ArenaWalls(const WorldSpec& world) {
  const double w = world.width_mm, h = world.height_mm, t = world.wall_thickness_mm;
  const auto box = [](const std::string& name, double x0, double y0, double x1, double y1) {
    return Obstacle{name, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  };
  return {box("wall_south", -t, -t, w + t, 0), box("wall_north", -t, h, w + t, h + t),
          box("wall_west", -t, 0, 0, h), box("wall_east", w, 0, w + t, h)};
}

Pose2D StartPose(const WorldSpec& world, const std::string& name) {
  std::string names;
  for (const auto& [pose_name, pose] : world.start_poses) {
    if (pose_name == name) return pose;
    names += (names.empty() ? "" : ", ") + pose_name;
  }
  throw WorldError(world.file, 0, "start_poses", "no start pose '" + name + "' (have: " + names + ")");
}

}  // namespace sim
}  // namespace bayes_imitation
