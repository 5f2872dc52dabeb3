#ifndef BAYES_IMITATION_CORE_FEATURES_SCAN_RESAMPLING_H_
#define BAYES_IMITATION_CORE_FEATURES_SCAN_RESAMPLING_H_

#include <vector>

#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// Geometry of a laser with another field of view or resolution: reading j
// points at angle_min_deg + j * angle_increment_deg (robot frame, CCW positive).
struct LaserGeometry {
  double angle_min_deg = kFirstBeamDeg;
  double angle_increment_deg = kBeamStepDeg;
};

// Resamples readings (mm) to the paper's 161 beams by nearest angle, as the
// spec requires. Equal distances go to the lower reading index; a paper beam
// whose nearest reading index falls outside the laser's view is invalid (NaN).
// So a beam exactly half an increment below the first reading is invalid and
// one exactly half an increment above the last reading is not.
// A non-positive or non-finite increment gives an all-invalid scan.
Scan ResampleToPaperBeams(const std::vector<double>& ranges_mm, const LaserGeometry& geometry,
                          double time_s);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_SCAN_RESAMPLING_H_
