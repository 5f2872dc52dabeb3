#include "bayes_imitation/core/features/scan_resampling.h"

#include <cmath>
#include <limits>

namespace bayes_imitation {

Scan ResampleToPaperBeams(const std::vector<double>& ranges_mm, const LaserGeometry& geometry,
                          double time_s) {
  Scan scan;
  scan.time_s = time_s;
  scan.ranges_mm.fill(std::numeric_limits<double>::quiet_NaN());
  const double inc = geometry.angle_increment_deg;
  if (ranges_mm.empty() || !std::isfinite(inc) || inc <= 0.0 ||
      !std::isfinite(geometry.angle_min_deg)) {
    return scan;
  }
  const long last = static_cast<long>(ranges_mm.size()) - 1;
  for (int i = 0; i < kScanBeams; ++i) {
    const double position = (BeamAngleDeg(i) - geometry.angle_min_deg) / inc;
    // Halves round down so a tie picks the lower index; a tiny epsilon keeps
    // exact grid points from being pushed to the neighbour by rounding error.
    const long j = static_cast<long>(std::ceil(position - 0.5 - 1e-9));
    if (j < 0 || j > last) continue;
    scan.ranges_mm[i] = ranges_mm[static_cast<size_t>(j)];
  }
  return scan;
}

}  // namespace bayes_imitation
