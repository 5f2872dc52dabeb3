#ifndef BAYES_IMITATION_CORE_FEATURES_CONES_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_CONES_FEATURE_MODEL_H_

#include <optional>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// Every cone's nearest reading in three levels (docs/models.md, "cones"):
// cell = sum_k level(m[k]) 3^k over the paper's six cones, 3^6 = 729 cells.
// It keeps what the paper's cell drops (how far the other four cones are)
// and drops its fine distance, so a cones cell does not determine a paper
// cell: no coarse model.
class ConesFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kLevels = 3;
  static constexpr int kCells = 729;  // kLevels ^ PaperFeatureModel::kCones
  static constexpr double kNearMm = 500.0;   // level 0 below
  static constexpr double kFarMm = 1000.0;   // level 2 from here on

  std::string Name() const override { return "cones"; }
  int CellCount() const override { return kCells; }
  std::optional<int> Cell(const Scan& scan) const override;
  // Cell(scan, context) of the interface (= Cell(scan)) stays visible.
  using FeatureModelInterface::Cell;
  // e.g. "cones R->L 0 1 1 2 0 2 (<500/500-1000/>=1000 mm)".
  std::string DescribeCell(int cell) const override;

  // level(m) = 0 if m < 500, 1 if 500 <= m < 1000, else 2.
  static constexpr int LevelOf(double cone_min_mm) {
    return cone_min_mm < kNearMm ? 0 : cone_min_mm < kFarMm ? 1 : 2;
  }

 private:
  PaperFeatureModel paper_;  // the scan rules and the cone minima m[k]
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_CONES_FEATURE_MODEL_H_
