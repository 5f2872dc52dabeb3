#include "bayes_imitation/experiments/clearance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

namespace bayes_imitation {
namespace experiments {
namespace {

using Box = ClearanceMap::Box;

// Why not one std::hypot per vertex-edge pair: the lost detector and the
// scripted operator ask this two or three times a scan, and those hypots were
// a fifth of a teaching session. The result is the same number: candidates
// are compared by their squared distance first, and hypot (the rounding the
// answer always had) is taken only of those that can still be the smallest.
struct Nearest {
  double hypot = std::numeric_limits<double>::infinity();
  double squared = std::numeric_limits<double>::infinity();  // of the same candidate

  // Considers the offset (qx, qy) from a footprint point to its nearest point on an edge.
  void Offer(double qx, double qy) {
    const double squared_now = qx * qx + qy * qy;
    // 1e-9 relative is far above the few ulps by which squared sums and hypot
    // can disagree, so a skipped candidate's hypot is never the smaller one.
    if (squared_now > squared * (1.0 + 1e-9)) return;
    const double h = std::hypot(qx, qy);
    if (h < hypot) {
      hypot = h;
      squared = squared_now;
    }
  }
};

void PointSegment(const sim::PointMm& p, const sim::PointMm& a, const sim::PointMm& b, Nearest* nearest) {
  const double dx = b.x_mm - a.x_mm, dy = b.y_mm - a.y_mm;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x_mm - a.x_mm) * dx + (p.y_mm - a.y_mm) * dy) / len2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  nearest->Offer(p.x_mm - (a.x_mm + t * dx), p.y_mm - (a.y_mm + t * dy));
}

// Whether p lies inside the convex counter-clockwise polygon.
template <typename Polygon>
bool Inside(const sim::PointMm& p, const Polygon& poly) {
  const size_t n = std::size(poly);
  for (size_t i = 0; i < n; ++i) {
    const sim::PointMm& a = poly[i];
    const sim::PointMm& b = poly[(i + 1) % n];
    if ((b.x_mm - a.x_mm) * (p.y_mm - a.y_mm) - (b.y_mm - a.y_mm) * (p.x_mm - a.x_mm) < 0) return false;
  }
  return true;
}

// Distance between two convex polygons; 0 when one has a vertex in the other
// (enough for the rectangles and boxes of our worlds).
template <typename A, typename B>
double PolygonDistance(const A& a, const B& b) {
  for (const auto& p : a) {
    if (Inside(p, b)) return 0.0;
  }
  for (const auto& p : b) {
    if (Inside(p, a)) return 0.0;
  }
  Nearest nearest;
  const size_t na = std::size(a), nb = std::size(b);
  for (size_t i = 0; i < na; ++i) {
    for (const auto& p : b) PointSegment(p, a[i], a[(i + 1) % na], &nearest);
  }
  for (size_t i = 0; i < nb; ++i) {
    for (const auto& p : a) PointSegment(p, b[i], b[(i + 1) % nb], &nearest);
  }
  return nearest.hypot;
}

Box BoundsOf(const std::vector<sim::PointMm>& polygon) {
  Box box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& p : polygon) {
    box.x0 = std::min(box.x0, p.x_mm);
    box.x1 = std::max(box.x1, p.x_mm);
    box.y0 = std::min(box.y0, p.y_mm);
    box.y1 = std::max(box.y1, p.y_mm);
  }
  return box;
}

}  // namespace

ClearanceMap::ClearanceMap(const sim::WorldSpec& world)
    : width_mm_(world.width_mm),
      height_mm_(world.height_mm),
      length_mm_(world.robot.length_mm),
      robot_width_mm_(world.robot.width_mm) {
  for (const auto& o : world.obstacles) polygons_.push_back(o.vertices);
  for (const auto& o : sim::ArenaWalls(world)) polygons_.push_back(o.vertices);
  for (const auto& polygon : polygons_) bounds_.push_back(BoundsOf(polygon));
}

double ClearanceMap::FootprintClearanceMm(const Pose2D& pose) const {
  const double c = std::cos(pose.theta_deg * M_PI / 180.0), s = std::sin(pose.theta_deg * M_PI / 180.0);
  const double hl = length_mm_ / 2, hw = robot_width_mm_ / 2;
  std::array<sim::PointMm, 4> footprint;
  Box box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  int k = 0;
  for (const auto& [fx, fy] : {std::pair<double, double>{hl, -hw}, {hl, hw}, {-hl, hw}, {-hl, -hw}}) {
    const sim::PointMm p{pose.x_mm + c * fx - s * fy, pose.y_mm + s * fx + c * fy};
    footprint[k++] = p;
    box.x0 = std::min(box.x0, p.x_mm);
    box.x1 = std::max(box.x1, p.x_mm);
    box.y0 = std::min(box.y0, p.y_mm);
    box.y1 = std::max(box.y1, p.y_mm);
  }
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygons_.size(); ++i) {
    // The gap between the bounding boxes is a lower bound of the distance:
    // a polygon whose box lies further than the best so far cannot be nearer.
    const Box& b = bounds_[i];
    const double gx = std::max({0.0, b.x0 - box.x1, box.x0 - b.x1});
    const double gy = std::max({0.0, b.y0 - box.y1, box.y0 - b.y1});
    if (gx * gx + gy * gy > best * best * (1.0 + 1e-9) + 1e-9) continue;
    best = std::min(best, PolygonDistance(footprint, polygons_[i]));
  }
  return best;
}

double ClearanceMap::DistanceToArenaWallMm(const sim::PointMm& p) const {
  return std::min(std::min(p.x_mm, width_mm_ - p.x_mm), std::min(p.y_mm, height_mm_ - p.y_mm));
}

}  // namespace experiments
}  // namespace bayes_imitation
