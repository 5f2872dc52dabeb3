#ifndef BAYES_IMITATION_CORE_FEATURES_SCAN_H_
#define BAYES_IMITATION_CORE_FEATURES_SCAN_H_

#include <array>
#include <cstddef>

namespace bayes_imitation {

// The paper's URG geometry (docs/models.md, "paper"): 161 one-degree beams,
// beam i at (-80 + i) degrees, x forward, y left, counter-clockwise positive.
constexpr int kScanBeams = 161;
constexpr double kFirstBeamDeg = -80.0;
constexpr double kBeamStepDeg = 1.0;
// Readings in [kMinValidRangeMm, kMaxRangeMm] are valid; above it (or +inf)
// count as kMaxRangeMm; below it, NaN and -inf are invalid.
constexpr double kMinValidRangeMm = 20.0;
constexpr double kMaxRangeMm = 3995.0;

// Angle of beam `i` in degrees in the robot frame.
constexpr double BeamAngleDeg(int i) { return kFirstBeamDeg + kBeamStepDeg * i; }

// One laser scan in the paper's 161-beam geometry. Raw readings are kept as
// they came (NaN, inf, error codes below 20 mm); the feature model applies the
// validity rules.
struct Scan {
  double time_s = 0.0;  // seconds since the start of the log or session
  std::array<double, kScanBeams> ranges_mm{};  // beam i at BeamAngleDeg(i)
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_SCAN_H_
