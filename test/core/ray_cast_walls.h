#ifndef BAYES_IMITATION_TEST_CORE_RAY_CAST_WALLS_H_
#define BAYES_IMITATION_TEST_CORE_RAY_CAST_WALLS_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace testing_util {

// A wall from (x0, y0) to (x1, y1), mm.
struct WallSegment {
  double x0, y0, x1, y1;
};

// The tests' independent laser: each beam's range is the distance to the
// first wall along it (by hand, so the Box2D simulator is not what checks
// itself), kMaxRangeMm where no wall is hit. The laser sits laser_x_mm ahead
// of the robot's centre. Other fields of `scan` are kept.
inline Scan RayCastScan(Scan scan, const std::vector<WallSegment>& walls, const Pose2D& robot,
                        double laser_x_mm) {
  const double c = std::cos(localisation::DegToRad(robot.theta_deg));
  const double s = std::sin(localisation::DegToRad(robot.theta_deg));
  const double ox = robot.x_mm + c * laser_x_mm, oy = robot.y_mm + s * laser_x_mm;
  for (int b = 0; b < kScanBeams; ++b) {
    const double a = localisation::DegToRad(robot.theta_deg + BeamAngleDeg(b));
    const double dx = std::cos(a), dy = std::sin(a);
    double best = kMaxRangeMm;
    for (const WallSegment& w : walls) {  // o + t d = p0 + u (p1 - p0)
      const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
      const double den = dx * ey - dy * ex;
      if (std::fabs(den) < 1e-12) continue;
      const double t = ((w.x0 - ox) * ey - (w.y0 - oy) * ex) / den;
      const double u = ((w.x0 - ox) * dy - (w.y0 - oy) * dx) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    scan.ranges_mm[static_cast<size_t>(b)] = best;
  }
  return scan;
}

}  // namespace testing_util
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_CORE_RAY_CAST_WALLS_H_
