#include "bayes_imitation/core/features/mixture_feature_model.h"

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

}  // namespace bayes_imitation
