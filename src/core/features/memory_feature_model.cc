#include "bayes_imitation/core/features/memory_feature_model.h"

#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {

const char* MemoryFeatureModel::RotationBinName(int bin) {
  static const char* const kNames[kRotationBins] = {"right", "straight", "left"};
  return bin >= 0 && bin < kRotationBins ? kNames[bin] : "invalid";
}

std::optional<int> MemoryFeatureModel::Cell(const Scan& scan) const {
  const std::optional<int> paper = paper_->Cell(scan);
  if (!paper) return std::nullopt;
  return kRotationBins * *paper + kStraight;
}

std::optional<int> MemoryFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  const std::optional<int> paper = paper_->Cell(scan);
  if (!paper) return std::nullopt;
  // No previous step (start of a run, after a gap): as if driving straight.
  const int bin = context.previous ? RotationBin(context.previous->rot_deg_s) : kStraight;
  return kRotationBins * *paper + bin;
}

std::string MemoryFeatureModel::DescribeCell(int cell) const {
  if (cell < 0 || cell >= kCells) return "invalid cell " + std::to_string(cell);
  return paper_->DescribeCell(CoarseCell(cell)) + " | previous: " + RotationBinName(cell % kRotationBins);
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(MemoryFeatureModel, "memory", 3,
                                       "the paper's cell x the previous action's turn (3 bins) = 540 cells")

}  // namespace bayes_imitation
