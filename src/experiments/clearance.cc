#include "bayes_imitation/experiments/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bayes_imitation {
namespace experiments {
namespace {

double PointSegmentDistance(const sim::PointMm& p, const sim::PointMm& a, const sim::PointMm& b) {
  const double dx = b.x_mm - a.x_mm, dy = b.y_mm - a.y_mm;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x_mm - a.x_mm) * dx + (p.y_mm - a.y_mm) * dy) / len2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(p.x_mm - (a.x_mm + t * dx), p.y_mm - (a.y_mm + t * dy));
}

// Whether p lies inside the convex counter-clockwise polygon.
bool Inside(const sim::PointMm& p, const std::vector<sim::PointMm>& poly) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const sim::PointMm& a = poly[i];
    const sim::PointMm& b = poly[(i + 1) % poly.size()];
    if ((b.x_mm - a.x_mm) * (p.y_mm - a.y_mm) - (b.y_mm - a.y_mm) * (p.x_mm - a.x_mm) < 0) return false;
  }
  return true;
}

// Distance between two convex polygons; 0 when one has a vertex in the other
// (enough for the rectangles and boxes of our worlds).
double PolygonDistance(const std::vector<sim::PointMm>& a, const std::vector<sim::PointMm>& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : a) {
    if (Inside(p, b)) return 0.0;
  }
  for (const auto& p : b) {
    if (Inside(p, a)) return 0.0;
  }
  for (size_t i = 0; i < a.size(); ++i) {
    for (const auto& p : b) best = std::min(best, PointSegmentDistance(p, a[i], a[(i + 1) % a.size()]));
  }
  for (size_t i = 0; i < b.size(); ++i) {
    for (const auto& p : a) best = std::min(best, PointSegmentDistance(p, b[i], b[(i + 1) % b.size()]));
  }
  return best;
}

}  // namespace

ClearanceMap::ClearanceMap(const sim::WorldSpec& world)
    : width_mm_(world.width_mm),
      height_mm_(world.height_mm),
      length_mm_(world.robot.length_mm),
      robot_width_mm_(world.robot.width_mm) {
  for (const auto& o : world.obstacles) polygons_.push_back(o.vertices);
  for (const auto& o : sim::ArenaWalls(world)) polygons_.push_back(o.vertices);
}

double ClearanceMap::FootprintClearanceMm(const Pose2D& pose) const {
  const double c = std::cos(pose.theta_deg * M_PI / 180.0), s = std::sin(pose.theta_deg * M_PI / 180.0);
  const double hl = length_mm_ / 2, hw = robot_width_mm_ / 2;
  std::vector<sim::PointMm> footprint;
  for (const auto& [fx, fy] : {std::pair<double, double>{hl, -hw}, {hl, hw}, {-hl, hw}, {-hl, -hw}}) {
    footprint.push_back({pose.x_mm + c * fx - s * fy, pose.y_mm + s * fx + c * fy});
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto& poly : polygons_) best = std::min(best, PolygonDistance(footprint, poly));
  return best;
}

double ClearanceMap::DistanceToArenaWallMm(const sim::PointMm& p) const {
  return std::min(std::min(p.x_mm, width_mm_ - p.x_mm), std::min(p.y_mm, height_mm_ - p.y_mm));
}

}  // namespace experiments
}  // namespace bayes_imitation
