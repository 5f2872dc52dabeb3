#include "sim_markers.h"

#include <cmath>

#include <geometry_msgs/Point.h>

#include "bayes_imitation/ros/msg_conversion.h"

namespace bayes_imitation {
namespace {

constexpr double kObstacleHeightM = 0.4;

geometry_msgs::Point Point(double x_mm, double y_mm, double z_m = 0.0) {
  geometry_msgs::Point p;
  p.x = MetresFromMm(x_mm);
  p.y = MetresFromMm(y_mm);
  p.z = z_m;
  return p;
}

visualization_msgs::Marker Base(const std::string& frame, const std::string& ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.a = 1.0;
  return m;
}

void SetColor(visualization_msgs::Marker* m, float r, float g, float b, float a = 1.0f) {
  m->color.r = r;
  m->color.g = g;
  m->color.b = b;
  m->color.a = a;
}

// A convex polygon extruded to a prism, as a triangle list.
visualization_msgs::Marker Prism(const sim::Obstacle& obstacle, const std::string& frame, int id, bool wall) {
  visualization_msgs::Marker m = Base(frame, wall ? "walls" : "obstacles", id, visualization_msgs::Marker::TRIANGLE_LIST);
  if (wall) SetColor(&m, 0.35f, 0.35f, 0.4f);
  else SetColor(&m, 0.55f, 0.45f, 0.35f);
  const auto& v = obstacle.vertices;
  for (size_t i = 1; i + 1 < v.size(); ++i) {  // top face, a fan
    m.points.push_back(Point(v[0].x_mm, v[0].y_mm, kObstacleHeightM));
    m.points.push_back(Point(v[i].x_mm, v[i].y_mm, kObstacleHeightM));
    m.points.push_back(Point(v[i + 1].x_mm, v[i + 1].y_mm, kObstacleHeightM));
  }
  for (size_t i = 0; i < v.size(); ++i) {  // sides, two triangles per edge
    const auto& a = v[i];
    const auto& b = v[(i + 1) % v.size()];
    m.points.push_back(Point(a.x_mm, a.y_mm, 0));
    m.points.push_back(Point(b.x_mm, b.y_mm, 0));
    m.points.push_back(Point(b.x_mm, b.y_mm, kObstacleHeightM));
    m.points.push_back(Point(a.x_mm, a.y_mm, 0));
    m.points.push_back(Point(b.x_mm, b.y_mm, kObstacleHeightM));
    m.points.push_back(Point(a.x_mm, a.y_mm, kObstacleHeightM));
  }
  return m;
}

visualization_msgs::Marker Arrow(const Pose2D& pose, const std::string& frame, const std::string& ns, int id) {
  visualization_msgs::Marker m = Base(frame, ns, id, visualization_msgs::Marker::ARROW);
  const double yaw = RadiansFromDeg(pose.theta_deg);
  m.points.push_back(Point(pose.x_mm, pose.y_mm, 0.02));
  m.points.push_back(Point(pose.x_mm + 350 * std::cos(yaw), pose.y_mm + 350 * std::sin(yaw), 0.02));
  m.scale.x = 0.05;  // shaft diameter
  m.scale.y = 0.12;  // head diameter
  m.scale.z = 0.12;  // head length
  return m;
}

visualization_msgs::Marker Label(const std::string& text, double x_mm, double y_mm, const std::string& frame, int id) {
  visualization_msgs::Marker m = Base(frame, "labels", id, visualization_msgs::Marker::TEXT_VIEW_FACING);
  m.pose.position = Point(x_mm, y_mm, 0.5);
  m.scale.z = 0.18;
  m.text = text;
  SetColor(&m, 1.0f, 1.0f, 1.0f);
  return m;
}

}  // namespace

visualization_msgs::MarkerArray WorldMarkers(const sim::WorldSpec& world, const std::string& frame) {
  visualization_msgs::MarkerArray array;
  int id = 0;
  for (const sim::Obstacle& wall : sim::ArenaWalls(world)) array.markers.push_back(Prism(wall, frame, id++, true));
  for (const sim::Obstacle& obstacle : world.obstacles) {
    array.markers.push_back(Prism(obstacle, frame, id++, false));
    double cx = 0, cy = 0;
    for (const auto& p : obstacle.vertices) {
      cx += p.x_mm / obstacle.vertices.size();
      cy += p.y_mm / obstacle.vertices.size();
    }
    array.markers.push_back(Label(obstacle.name, cx, cy, frame, id++));
  }
  for (const auto& [name, pose] : world.start_poses) {
    visualization_msgs::Marker arrow = Arrow(pose, frame, "start_poses", id++);
    SetColor(&arrow, 0.2f, 0.4f, 1.0f);
    array.markers.push_back(arrow);
    array.markers.push_back(Label(name, pose.x_mm + 280, pose.y_mm, frame, id++));
  }
  for (const sim::StartRegion& region : world.start_regions) {
    visualization_msgs::Marker m = Base(frame, "start_regions", id++, visualization_msgs::Marker::LINE_STRIP);
    SetColor(&m, 1.0f, 0.85f, 0.2f);
    m.scale.x = 0.015;
    const double x0 = region.x_mm.first, x1 = region.x_mm.second, y0 = region.y_mm.first, y1 = region.y_mm.second;
    for (const auto& p : {Point(x0, y0, 0.01), Point(x1, y0, 0.01), Point(x1, y1, 0.01), Point(x0, y1, 0.01),
                          Point(x0, y0, 0.01)}) {
      m.points.push_back(p);
    }
    array.markers.push_back(m);
  }
  visualization_msgs::Marker goal = Arrow(world.goal.pose, frame, "goal", id++);
  SetColor(&goal, 0.1f, 0.9f, 0.2f);
  array.markers.push_back(goal);
  visualization_msgs::Marker tolerance = Base(frame, "goal", id++, visualization_msgs::Marker::LINE_STRIP);
  SetColor(&tolerance, 0.1f, 0.9f, 0.2f);
  tolerance.scale.x = 0.015;
  for (int i = 0; i <= 48; ++i) {
    const double a = 2 * M_PI * i / 48;
    tolerance.points.push_back(Point(world.goal.pose.x_mm + world.goal.position_tolerance_mm * std::cos(a),
                                     world.goal.pose.y_mm + world.goal.position_tolerance_mm * std::sin(a), 0.01));
  }
  array.markers.push_back(tolerance);
  array.markers.push_back(Label("goal", world.goal.pose.x_mm - world.goal.position_tolerance_mm - 250,
                                world.goal.pose.y_mm, frame, id++));
  return array;
}

}  // namespace bayes_imitation
