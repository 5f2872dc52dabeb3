#include "bayes_imitation/core/features/config_side_feature_model.h"

#include <sstream>

#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {

std::optional<int> ConfigSideFeatureModel::Cell(const Scan& scan) const {
  (void)scan;
  return std::nullopt;
}

std::optional<int> ConfigSideFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  if (!context.odometry) return std::nullopt;
  const std::optional<int> pose = ConfigFeatureModel::PoseBin(*context.odometry);
  if (!pose) return std::nullopt;
  const std::optional<int> side = side_->Cell(scan);
  if (!side) return std::nullopt;
  return kPoseBins * *side + *pose;
}

std::string ConfigSideFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  // config's description of the same pose bin (its paper part dropped), so
  // both models name a pose alike.
  const std::string config = config_.DescribeCell(cell % kPoseBins);
  out << side_->DescribeCell(CoarseCell(cell)) << config.substr(config.find(" | "));
  return out.str();
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(ConfigSideFeatureModel, "config_side", 8,
                                       "side_weighted's cell x config's odometry pose = 18432 cells")

}  // namespace bayes_imitation
