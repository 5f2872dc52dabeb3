#ifndef BAYES_IMITATION_CORE_FEATURES_SIDE_WEIGHTED_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_SIDE_WEIGHTED_FEATURE_MODEL_H_

#include <optional>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// The wall-following model the paper proposes in its Section 3.3 ("takes more
// into account detections at the sides of the robot, with little focus on
// the front"), exactly as docs/side_weighted_model.md: the left side in eight
// lateral distances and three orientations, the front in three distances, the
// right side in two: 8 x 3 x 3 x 2 = 144 cells. Named "side_weighted".
class SideWeightedFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kLeftDistances = 8;     // LD 0..7
  static constexpr int kLeftOrientations = 3;  // LO 0 closing, 1 parallel, 2 opening
  static constexpr int kFrontDistances = 3;    // FD 0..2
  static constexpr int kRightDistances = 2;    // RD 0..1
  static constexpr int kCells = kLeftDistances * kLeftOrientations * kFrontDistances * kRightDistances;
  // Sectors by beam index (beam i at -80 + i deg).
  static constexpr int kRightEnd = 40;       // right: beams 0..39
  static constexpr int kFrontEnd = 121;      // front: beams 40..120
  static constexpr int kLeftRearBegin = 141;  // left front: 121..140, left rear: 141..160
  static constexpr double kLeftBinMm = 100.0;
  static constexpr double kOrientationCapMm = 1000.0;
  static constexpr double kParallelBandMm = 20.0;
  static constexpr double kFrontNearMm = 450.0;
  static constexpr double kFrontMidMm = 900.0;
  static constexpr double kRightNearMm = 450.0;

  // Everything the model derives from one scan, for tools and tests.
  struct Features {
    double left_mm = 0.0;        // L: smallest lateral distance on the left
    double left_front_mm = 0.0;  // Lf, beams 121..140
    double left_rear_mm = 0.0;   // Lr, beams 141..160
    double front_mm = 0.0;       // F: smallest reading in front
    double right_mm = 0.0;       // R: smallest lateral distance on the right
    int left_distance = 0;       // LD
    int left_orientation = 0;    // LO
    int front_distance = 0;      // FD
    int right_distance = 0;      // RD
    int cell = 0;                // 18 LD + 6 LO + 2 FD + RD
  };

  std::string Name() const override { return "side_weighted"; }
  int CellCount() const override { return kCells; }
  std::optional<int> Cell(const Scan& scan) const override;
  // e.g. "LD=4 (400-499 mm) LO=parallel FD=far RD=far".
  std::string DescribeCell(int cell) const override;

  // All intermediate values; nullopt when fewer than half the readings are valid.
  std::optional<Features> Compute(const Scan& scan) const;

  static constexpr int CellOf(int ld, int lo, int fd, int rd) { return 18 * ld + 6 * lo + 2 * fd + rd; }
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_SIDE_WEIGHTED_FEATURE_MODEL_H_
