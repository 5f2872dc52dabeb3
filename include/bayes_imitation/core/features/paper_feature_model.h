#ifndef BAYES_IMITATION_CORE_FEATURES_PAPER_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_PAPER_FEATURE_MODEL_H_

#include <array>
#include <optional>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// The paper's Distance x Angle model, exactly as shared/spec/features.md:
// 6 distances x 30 ordered cone pairs = 180 cells.
class PaperFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kCones = 6;
  static constexpr int kDistances = 6;
  static constexpr int kAngles = 30;
  static constexpr int kCells = kDistances * kAngles;
  static constexpr double kDistanceClipMm = 600.0;

  // Everything the model derives from one scan, for tools and rviz.
  struct Features {
    std::array<double, kCones> cone_min_mm{};  // m[k], 3995 for a cone with no valid reading
    int distance = 0;                          // D, 1..6
    int first_cone = 0;                        // a
    int second_cone = 0;                       // b
    int angle = 0;                             // A, 0..29
    int cell = 0;                              // 30 * (D - 1) + A
  };

  std::string Name() const override { return "paper"; }
  int CellCount() const override { return kCells; }
  std::optional<int> Cell(const Scan& scan) const override;
  std::string DescribeCell(int cell) const override;

  // All intermediate values; nullopt when fewer than half the readings are valid.
  std::optional<Features> Compute(const Scan& scan) const;

  // cone(i) = min(5, floor(6 * i / 160)).
  static constexpr int ConeOfBeam(int beam) {
    const int cone = kCones * beam / (kScanBeams - 1);
    return cone < kCones - 1 ? cone : kCones - 1;
  }
  // A = 5 * a + (b < a ? b : b - 1).
  static constexpr int AngleOf(int a, int b) { return 5 * a + (b < a ? b : b - 1); }
  // Inverse of AngleOf: the ordered cone pair (a, b) of angle A.
  static void ConesOfAngle(int angle, int* a, int* b);
  // D from the nearest reading: lround(min(r, 600) / 100), halves up, 0 merged into 1.
  static int DistanceOf(double nearest_mm);
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_PAPER_FEATURE_MODEL_H_
