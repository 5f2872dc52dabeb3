#ifndef BAYES_IMITATION_CORE_FEATURES_CONFIG_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_CONFIG_FEATURE_MODEL_H_

#include <memory>
#include <optional>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"

namespace bayes_imitation {

// The paper's cell refined by where the odometry says the robot is
// (docs/models.md, "config"): 1 m squares of an 8 m x 4 m area and four
// headings, 128 pose bins; cell = 128 P + pose, 180 x 128 = 23040 cells.
// The same scan at two places of a route can need different actions.
class ConfigFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kXBins = 8;
  static constexpr int kYBins = 4;
  static constexpr int kHeadings = 4;  // 0 east, 1 north, 2 west, 3 south (4 or 8)
  static constexpr double kHeadingStepDeg = 360.0 / kHeadings;
  static constexpr double kBinMm = 1000.0;
  static constexpr int kPoseBins = kXBins * kYBins * kHeadings;
  static constexpr int kCells = PaperFeatureModel::kCells * kPoseBins;

  // pose = 16 xb + 4 yb + hb with xb = clamp(floor(x / 1000), 0, 7),
  // yb = clamp(floor(y / 1000), 0, 3), hb = lround(theta / 90) mod 4 (halves
  // away from zero); nullopt for a non-finite x, y or theta.
  static std::optional<int> PoseBin(const Pose2D& odometry);

  std::string Name() const override { return "config"; }
  int CellCount() const override { return kCells; }
  // Always nullopt: the cell needs the odometry.
  std::optional<int> Cell(const Scan& scan) const override;
  // 128 P + pose; nullopt without odometry (or without a paper cell).
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "D=3 A=15 (cones 3,0) | pose x 1000-1999 mm, y 0-999 mm, heading south".
  std::string DescribeCell(int cell) const override;

  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return paper_; }
  int CoarseCell(int cell) const override { return cell / kPoseBins; }
  bool NeedsOdometry() const override { return true; }

 private:
  std::shared_ptr<const PaperFeatureModel> paper_ = std::make_shared<PaperFeatureModel>();
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_CONFIG_FEATURE_MODEL_H_
