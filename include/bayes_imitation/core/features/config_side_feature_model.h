#ifndef BAYES_IMITATION_CORE_FEATURES_CONFIG_SIDE_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_CONFIG_SIDE_FEATURE_MODEL_H_

#include <memory>
#include <optional>
#include <string>

#include "bayes_imitation/core/features/config_feature_model.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/side_weighted_feature_model.h"
#include "bayes_imitation/core/features/step_context.h"

namespace bayes_imitation {

// side_weighted's cell refined by config's coarse odometry pose
// (docs/models.md, "config_side"): cell = 128 S + pose, 144 x 128 = 18432
// cells, backing off to side_weighted (S = cell / 128). The scan part keeps
// the left wall's fine distance and orientation (no zigzag along a wall);
// the pose tells apart places whose scans look alike.
class ConfigSideFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kPoseBins = ConfigFeatureModel::kPoseBins;
  static constexpr int kCells = SideWeightedFeatureModel::kCells * kPoseBins;

  std::string Name() const override { return "config_side"; }
  int CellCount() const override { return kCells; }
  // Always nullopt: the cell needs the odometry.
  std::optional<int> Cell(const Scan& scan) const override;
  // 128 S + ConfigFeatureModel::PoseBin(odometry); nullopt without odometry
  // or without a side_weighted cell.
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "LD=4 (400-499 mm) LO=parallel FD=mid RD=far | pose x 7000+ mm, y 3000+ mm,
  // heading south".
  std::string DescribeCell(int cell) const override;

  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return side_; }
  int CoarseCell(int cell) const override { return cell / kPoseBins; }
  bool NeedsOdometry() const override { return true; }

 private:
  std::shared_ptr<const SideWeightedFeatureModel> side_ = std::make_shared<SideWeightedFeatureModel>();
  ConfigFeatureModel config_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_CONFIG_SIDE_FEATURE_MODEL_H_
