#include "bayes_imitation/experiments/route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace bayes_imitation {
namespace experiments {
namespace {

double Clamp(double v, double lo, double hi) { return std::max(lo, std::min(hi, v)); }

}  // namespace

Route::Route(std::vector<sim::PointMm> waypoints, bool loop) : points_(std::move(waypoints)), loop_(loop) {
  if (points_.size() < 2) throw std::invalid_argument("a route needs at least two waypoints");
  if (loop_) points_.push_back(points_.front());
  cumulative_mm_.push_back(0.0);
  for (size_t i = 1; i < points_.size(); ++i) {
    total_mm_ += std::hypot(points_[i].x_mm - points_[i - 1].x_mm, points_[i].y_mm - points_[i - 1].y_mm);
    cumulative_mm_.push_back(total_mm_);
  }
  if (!(total_mm_ > 0)) throw std::invalid_argument("a route must have a positive length");
}

sim::PointMm Route::PointAt(double s_mm) const {
  double s = loop_ ? s_mm - std::floor(s_mm / total_mm_) * total_mm_ : Clamp(s_mm, 0.0, total_mm_);
  size_t i = std::upper_bound(cumulative_mm_.begin(), cumulative_mm_.end(), s) - cumulative_mm_.begin();
  i = std::min(std::max<size_t>(i, 1), points_.size() - 1);
  const double len = cumulative_mm_[i] - cumulative_mm_[i - 1];
  const double t = len > 0 ? (s - cumulative_mm_[i - 1]) / len : 0.0;
  return {points_[i - 1].x_mm + t * (points_[i].x_mm - points_[i - 1].x_mm),
          points_[i - 1].y_mm + t * (points_[i].y_mm - points_[i - 1].y_mm)};
}

sim::PointMm Route::DirectionAt(double s_mm) const {
  double s = loop_ ? s_mm - std::floor(s_mm / total_mm_) * total_mm_ : Clamp(s_mm, 0.0, total_mm_);
  size_t i = std::upper_bound(cumulative_mm_.begin(), cumulative_mm_.end(), s) - cumulative_mm_.begin();
  i = std::min(std::max<size_t>(i, 1), points_.size() - 1);
  const double dx = points_[i].x_mm - points_[i - 1].x_mm, dy = points_[i].y_mm - points_[i - 1].y_mm;
  const double len = std::hypot(dx, dy);
  return {dx / len, dy / len};
}

RouteProjection Route::Project(const sim::PointMm& p) const {
  return ProjectNear(p, 0.0, 0.0, total_mm_);
}

RouteProjection Route::ProjectNear(const sim::PointMm& p, double s_hint, double back_mm,
                                   double ahead_mm) const {
  double lo = s_hint - back_mm, hi = s_hint + ahead_mm;
  if (!loop_) {
    lo = Clamp(lo, 0.0, total_mm_);
    hi = Clamp(hi, 0.0, total_mm_);
  }
  RouteProjection best;
  double best_d = std::numeric_limits<double>::infinity();
  // Walk the laps the window touches, segment by segment.
  const double lap_lo = loop_ ? std::floor(lo / total_mm_) : 0.0;
  const double lap_hi = loop_ ? std::floor(hi / total_mm_) : 0.0;
  for (double lap = lap_lo; lap <= lap_hi; lap += 1.0) {
    const double base = lap * total_mm_;
    for (size_t i = 1; i < points_.size(); ++i) {
      const double s0 = base + cumulative_mm_[i - 1], s1 = base + cumulative_mm_[i];
      if (s1 < lo || s0 > hi) continue;
      const double dx = points_[i].x_mm - points_[i - 1].x_mm, dy = points_[i].y_mm - points_[i - 1].y_mm;
      const double len2 = dx * dx + dy * dy;
      if (len2 <= 0) continue;
      double t = ((p.x_mm - points_[i - 1].x_mm) * dx + (p.y_mm - points_[i - 1].y_mm) * dy) / len2;
      const double len = std::sqrt(len2);
      t = Clamp(t, (std::max(lo, s0) - s0) / len, (std::min(hi, s1) - s0) / len);
      const double qx = points_[i - 1].x_mm + t * dx, qy = points_[i - 1].y_mm + t * dy;
      const double d = std::hypot(p.x_mm - qx, p.y_mm - qy);
      if (d < best_d) {
        best_d = d;
        best.s_mm = s0 + t * len;
        best.lateral_mm = d;
      }
    }
  }
  return best;
}

std::vector<double> Route::CornerArcLengths() const {
  std::vector<double> corners;
  const size_t last = loop_ ? points_.size() - 1 : points_.size() - 1;
  for (size_t i = 1; i < last; ++i) corners.push_back(cumulative_mm_[i]);
  return corners;
}

Route RouteForWorld(const sim::WorldSpec& world) {
  if (!world.route) {
    throw sim::WorldError(world.file, 0, "route",
                          "world '" + world.name + "' has no route: teach and evaluate need the operator's route, "
                          "a block `route: {loop: false, waypoints_mm: [[x, y], ...]}` (worlds/README.md)");
  }
  return Route(world.route->waypoints_mm, world.route->loop);
}

}  // namespace experiments
}  // namespace bayes_imitation
