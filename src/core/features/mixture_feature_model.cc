#include "bayes_imitation/core/features/mixture_feature_model.h"

#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {

std::optional<int> MixtureFeatureModel::Cell(const Scan& scan) const {
  const std::optional<int> paper = paper_->Cell(scan);
  if (!paper) return std::nullopt;
  return kComponents * *paper;
}

std::string MixtureFeatureModel::DescribeCell(int cell) const {
  if (cell < 0 || cell >= kCells) return "invalid cell " + std::to_string(cell);
  return paper_->DescribeCell(CoarseCell(cell)) + " | component " +
         MemoryFeatureModel::RotationBinName(cell % kComponents);
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(MixtureFeatureModel, "mixture", 5,
                                       "the paper's cell with a mixture of up to 3 Gaussians = 540 cells")

}  // namespace bayes_imitation
