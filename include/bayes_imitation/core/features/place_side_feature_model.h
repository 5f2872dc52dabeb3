#ifndef BAYES_IMITATION_CORE_FEATURES_PLACE_SIDE_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_PLACE_SIDE_FEATURE_MODEL_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/core/features/side_weighted_feature_model.h"

namespace bayes_imitation {

// side_weighted's cell refined by the place that the `place` model
// localises (docs/models.md, "place_side"), with a confidence gate: while
// the belief is wide (position sd > kGateSpreadMm or heading sd >
// kGateSpreadDeg) the place bin is "not localised" (640), which no taught
// step has, so the decision backs off to the side_weighted cell instead of
// a wrong place's. cell = 641 S + bin, bin = 5 node + h of place (0..639)
// or 640; 144 x 641 = 92304 cells; backs off to side_weighted (S = cell /
// 641). Built by composition on PlaceFeatureModel: its map, its learning
// pass and its filter are used unchanged; only the scan part differs.
class PlaceSideFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kPlaceBins = PlaceFeatureModel::kPlaceBins + 1;  // 641
  static constexpr int kNotLocalised = PlaceFeatureModel::kPlaceBins;  // 640
  static constexpr int kCells = SideWeightedFeatureModel::kCells * kPlaceBins;
  static constexpr double kGateSpreadMm = 300.0;
  static constexpr double kGateSpreadDeg = 20.0;

  // Nothing learned yet: place's empty map.
  PlaceSideFeatureModel();
  // With a place model (PlaceFeatureModel's cells) that has learned a map;
  // throws std::invalid_argument for a null one.
  explicit PlaceSideFeatureModel(std::shared_ptr<const FeatureModelInterface> place);

  // 641 S + the place bin of a place cell (place_cell % 640).
  static int CellOf(int side_cell, int place_cell) {
    return kPlaceBins * side_cell + place_cell % PlaceFeatureModel::kPlaceBins;
  }
  // The place bin for a belief: kNotLocalised when it is wide.
  static bool Localised(const PlaceEstimate& estimate) {
    return estimate.spread_mm <= kGateSpreadMm && estimate.spread_deg <= kGateSpreadDeg;
  }

  std::string Name() const override { return "place_side"; }
  int CellCount() const override { return kCells; }
  // Always nullopt: the place needs the filter or the learning pass.
  std::optional<int> Cell(const Scan& scan) const override;
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "LD=4 (400-499 mm) LO=parallel FD=far RD=far | place bin 37" or
  // "... | not localised".
  std::string DescribeCell(int cell) const override;

  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return side_; }
  int CoarseCell(int cell) const override { return cell / kPlaceBins; }
  bool NeedsOdometry() const override { return true; }

  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table) const override;
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table, uint64_t seed) const override;
  std::unique_ptr<FeatureLearnerInterface> NewFeatureLearner() const override;
  bool HasFeatureLearner() const override { return true; }
  std::string LearnedText() const override { return place_->LearnedText(); }
  std::shared_ptr<const FeatureModelInterface> WithLearnedText(const std::string& text) const override;
  std::vector<FeatureModelParameter> Parameters() const override;

 private:
  std::shared_ptr<const SideWeightedFeatureModel> side_ = std::make_shared<SideWeightedFeatureModel>();
  std::shared_ptr<const FeatureModelInterface> place_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_PLACE_SIDE_FEATURE_MODEL_H_
