#ifndef BAYES_IMITATION_CORE_FEATURES_PAPER_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_PAPER_FEATURE_MODEL_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/cone_view.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// The paper's Distance x Angle model, exactly as docs/models.md ("paper"):
// 6 distances x 30 ordered cone pairs = 180 cells.
class PaperFeatureModel : public FeatureModelInterface, public ConeViewInterface {
 public:
  static constexpr int kCones = kConeCount;
  static constexpr int kDistances = 6;
  static constexpr int kAngles = 30;
  static constexpr int kCells = kDistances * kAngles;
  static constexpr double kDistanceClipMm = 600.0;

  // Everything the model derives from one scan, for tools and rviz.
  using Features = ConeFeatures;

  std::string Name() const override { return "paper"; }
  int CellCount() const override { return kCells; }
  std::optional<int> Cell(const Scan& scan) const override;
  std::string DescribeCell(int cell) const override;
  // The constants of the cells (beams, ranges, cones, distances, angles).
  std::vector<FeatureModelParameter> Parameters() const override;
  // The documented order of policy.h's NearestCellOrder.
  bool NearerCell(int cell, int x, int y) const override;
  const ConeViewInterface* ConeView() const override { return this; }
  std::optional<ConeFeatures> ConesOf(const Scan& scan) const override { return Compute(scan); }
  int DistanceOfCell(int cell) const override { return cell / kAngles + 1; }
  int AngleOfCell(int cell) const override { return cell % kAngles; }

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
