#ifndef BAYES_IMITATION_EXPERIMENTS_ROUTE_H_
#define BAYES_IMITATION_EXPERIMENTS_ROUTE_H_

#include <string>
#include <vector>

#include "bayes_imitation/sim/world.h"

namespace bayes_imitation {
namespace experiments {

// Where a point lies relative to a route.
struct RouteProjection {
  double s_mm = 0.0;        // arc length of the nearest route point (unwrapped for loops)
  double lateral_mm = 0.0;  // distance from the route
};

// Ground-truth route of a world as a polyline of waypoints (world mm). The
// scripted operator follows it and the lost detector measures progress along
// it; the learner never sees it. A loop route (wall following) repeats
// forever: arc length grows past Length() lap after lap.
class Route {
 public:
  // Throws std::invalid_argument with fewer than two waypoints.
  Route(std::vector<sim::PointMm> waypoints, bool loop);

  bool loop() const { return loop_; }
  // Length of the polyline (one lap for a loop).
  double Length() const { return total_mm_; }
  const std::vector<sim::PointMm>& waypoints() const { return points_; }
  // The route point at arc length s (clamped to the ends unless a loop).
  sim::PointMm PointAt(double s_mm) const;
  // Unit direction of the route at arc length s.
  sim::PointMm DirectionAt(double s_mm) const;
  // Nearest route point over the whole route (first lap for a loop).
  RouteProjection Project(const sim::PointMm& p) const;
  // Nearest route point with arc length in [s_hint - back_mm, s_hint + ahead_mm],
  // so a robot is tracked along the route instead of jumping to a parallel leg.
  RouteProjection ProjectNear(const sim::PointMm& p, double s_hint, double back_mm,
                              double ahead_mm) const;
  // Arc lengths of the interior waypoints (corners) of the first lap.
  std::vector<double> CornerArcLengths() const;

 private:
  std::vector<sim::PointMm> points_;  // for a loop the first point is repeated at the end
  std::vector<double> cumulative_mm_;
  double total_mm_ = 0.0;
  bool loop_ = false;
};

// The route the careful operator drives in `world`: its world file's
// `route:` block. Throws sim::WorldError (FILE:0: route: ...) for a world
// without one.
Route RouteForWorld(const sim::WorldSpec& world);

}  // namespace experiments
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_EXPERIMENTS_ROUTE_H_
