#ifndef BAYES_IMITATION_TEST_CORE_LEFT_WALL_SCANS_H_
#define BAYES_IMITATION_TEST_CORE_LEFT_WALL_SCANS_H_

// Hand-computable scans for the wall-following models' tests
// (side_weighted, config_side, place_side).
#include <algorithm>
#include <cmath>
#include <map>

#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// All readings 3995 except the given ones.
inline Scan Readings(const std::map<int, double>& set = {}) {
  Scan scan;
  scan.ranges_mm.fill(kMaxRangeMm);
  for (const auto& [i, r] : set) scan.ranges_mm[i] = r;
  return scan;
}

// A straight wall on the left at perpendicular distance d from the laser,
// the robot turned `towards_deg` towards it: beam i hits it when
// theta_i + towards > 0, at d / sin(theta_i + towards), capped at 3995.
inline Scan LeftWall(double d_mm, double towards_deg) {
  Scan scan = Readings();
  for (int i = 0; i < kScanBeams; ++i) {
    const double a = (BeamAngleDeg(i) + towards_deg) * M_PI / 180.0;
    if (std::sin(a) > 0) scan.ranges_mm[i] = std::min(kMaxRangeMm, d_mm / std::sin(a));
  }
  return scan;
}

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_CORE_LEFT_WALL_SCANS_H_
