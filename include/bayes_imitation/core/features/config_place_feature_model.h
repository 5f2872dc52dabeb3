#ifndef BAYES_IMITATION_CORE_FEATURES_CONFIG_PLACE_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_CONFIG_PLACE_FEATURE_MODEL_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/place_estimate.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {

// config's cells with the pose taken from the place filter instead of the
// raw odometry (docs/models.md, "config_place"): the paper cell x 1 m
// squares x 4 headings of the TAUGHT frame (the odometry frame of the first
// taught run, origin at its start, so coordinates are negative too). The
// squares are counted from -6.5 m, 13 x 13 of them, so the first start lies
// at a square's centre (a route leaving it never runs along an edge) and a
// world up to 6 m from it in any direction fits whatever its heading:
//   xb = clamp(floor((x + 6500) / 1000), 0, 12), yb likewise,
//   hb = lround(theta / 90) mod 4 (halves away from zero),
//   pose = 52 xb + 4 yb + hb, and pose 676 = "place not known" (the
//   filter's belief is wide: cluster spread > 150 mm or > 10 deg, or less
//   than half the weight in the mode cluster; or a taught step whose run is
//   not localised yet).
// cell = 677 P + pose, 180 x 677 = 121860 cells; backs off to the paper
// cell. The map, its learning pass and the filter are PlaceFeatureModel's
// (held by composition): this model only bins the estimate differently.
class ConfigPlaceFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kXBins = 13;
  static constexpr int kYBins = 13;
  static constexpr int kHeadings = 4;  // 0 taught +x, 1 +y, 2 -x, 3 -y
  static constexpr double kBinMm = 1000.0;
  static constexpr double kOffsetMm = 6500.0;  // the first bin starts at -6.5 m
  static constexpr int kUnplaced = kXBins * kYBins * kHeadings;  // 676
  static constexpr int kPoseBins = kUnplaced + 1;                // 677
  static constexpr int kCells = PaperFeatureModel::kCells * kPoseBins;
  // The confidence gate: wider than this is "place not known".
  static constexpr double kGateSpreadMm = 150.0;
  static constexpr double kGateSpreadDeg = 10.0;
  static constexpr double kGateClusterWeight = 0.5;

  // Nothing learned yet: an empty map.
  ConfigPlaceFeatureModel();
  // Localising in `place`'s map; throws std::invalid_argument for null.
  explicit ConfigPlaceFeatureModel(std::shared_ptr<const PlaceFeatureModel> place);

  // 52 xb + 4 yb + hb of a pose in the taught frame; nullopt for a non-finite one.
  static std::optional<int> PoseBin(const Pose2D& place);
  // True when the belief is narrow enough to key on (the gate above).
  static bool Confident(double spread_mm, double spread_deg, double cluster_weight);

  std::string Name() const override { return "config_place"; }
  int CellCount() const override { return kCells; }
  // Always nullopt: the place needs the filter or the learning pass.
  std::optional<int> Cell(const Scan& scan) const override;
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "D=3 A=15 (cones 3,0) | taught x -1500..-501 mm, y 1500..2499 mm, heading -y".
  std::string DescribeCell(int cell) const override;

  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return paper_; }
  int CoarseCell(int cell) const override { return cell / kPoseBins; }
  bool NeedsOdometry() const override { return true; }

  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table) const override;
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table, uint64_t seed) const override;
  std::unique_ptr<FeatureLearnerInterface> NewFeatureLearner() const override;
  bool HasFeatureLearner() const override { return true; }
  std::string LearnedText() const override { return place_->LearnedText(); }
  std::shared_ptr<const FeatureModelInterface> WithLearnedText(const std::string& text) const override;
  std::vector<FeatureModelParameter> Parameters() const override;

  const PlaceFeatureModel& place() const { return *place_; }

 private:
  std::shared_ptr<const PaperFeatureModel> paper_ = std::make_shared<PaperFeatureModel>();
  std::shared_ptr<const PlaceFeatureModel> place_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_CONFIG_PLACE_FEATURE_MODEL_H_
