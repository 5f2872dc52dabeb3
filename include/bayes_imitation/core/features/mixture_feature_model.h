#ifndef BAYES_IMITATION_CORE_FEATURES_MIXTURE_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_MIXTURE_FEATURE_MODEL_H_

#include <memory>
#include <optional>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/memory_feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"

namespace bayes_imitation {

// The paper's cell with a three-component mixture per cell (docs/models.md,
// "mixture"): the taught samples of paper cell P are split by their own turn
// (right, straight, left) into cells 3 P + k, so an operator who sometimes
// passes an obstacle left and sometimes right gets two Gaussians instead of
// one mean that drives into it. 180 x 3 = 540 cells.
class MixtureFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kComponents = MemoryFeatureModel::kRotationBins;
  static constexpr int kCells = PaperFeatureModel::kCells * kComponents;

  std::string Name() const override { return "mixture"; }
  int CellCount() const override { return kCells; }
  // 3 P, the first cell of P's group (the context does not matter).
  std::optional<int> Cell(const Scan& scan) const override;
  // Cell(scan, context) of the interface (= Cell(scan)) stays visible.
  using FeatureModelInterface::Cell;
  // e.g. "D=3 A=15 (cones 3,0) | component left".
  std::string DescribeCell(int cell) const override;

  int Components() const override { return kComponents; }
  // rb(taught rotation), the same bins as the memory model.
  int Component(const Velocities& taught) const override {
    return MemoryFeatureModel::RotationBin(taught.rot_deg_s);
  }

  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return paper_; }
  int CoarseCell(int cell) const override { return cell / kComponents; }

 private:
  std::shared_ptr<const PaperFeatureModel> paper_ = std::make_shared<PaperFeatureModel>();
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_MIXTURE_FEATURE_MODEL_H_
