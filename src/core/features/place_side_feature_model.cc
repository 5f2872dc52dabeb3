#include "bayes_imitation/core/features/place_side_feature_model.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/learning/cell_table.h"

namespace bayes_imitation {
namespace {

// Runs place's filter and swaps the scan part of its cell for side_weighted's.
class PlaceSideTracker : public CellTrackerInterface {
 public:
  PlaceSideTracker(const FeatureModelInterface& place, uint64_t seed)
      // place's tracker reads no CPT today; it gets an empty table of its
      // own size so that it could without knowing about this model.
      : place_table_(PlaceFeatureModel::kCells), place_(place.NewTracker(place_table_, seed)) {}

  std::optional<int> Update(const Scan& scan, const StepContext& context) override {
    // The filter sees every scan, also those without a cell.
    const std::optional<int> place_cell = place_->Update(scan, context);
    const std::optional<int> side = side_.Cell(scan);
    if (!side) return std::nullopt;
    const std::optional<PlaceEstimate> estimate = place_->Place();
    if (!place_cell || !estimate || !PlaceSideFeatureModel::Localised(*estimate)) {
      return PlaceSideFeatureModel::kPlaceBins * *side + PlaceSideFeatureModel::kNotLocalised;
    }
    return PlaceSideFeatureModel::CellOf(*side, *place_cell);
  }

  std::string Describe() const override { return place_->Describe(); }
  std::optional<PlaceEstimate> Place() const override { return place_->Place(); }
  bool PlaceUnknown() const override { return place_->PlaceUnknown(); }

 private:
  SideWeightedFeatureModel side_;
  CellTable place_table_;
  std::unique_ptr<CellTrackerInterface> place_;
};

// place's learning pass (it builds the map) with side_weighted's scan part.
class PlaceSideLearner : public FeatureLearnerInterface {
 public:
  explicit PlaceSideLearner(const FeatureModelInterface& place) : place_(place.NewFeatureLearner()) {}

  std::optional<int> Cell(const Scan& scan, const StepContext& context) override {
    const std::optional<int> place_cell = place_->Cell(scan, context);
    if (!place_cell) return std::nullopt;
    const std::optional<int> side = side_.Cell(scan);
    if (!side) return std::nullopt;
    return PlaceSideFeatureModel::CellOf(*side, *place_cell);
  }

  void ObserveTruth(const Pose2D& world_pose) override { place_->ObserveTruth(world_pose); }
  bool PlaceUnknown() const override { return place_->PlaceUnknown(); }

  std::shared_ptr<const FeatureModelInterface> Learned() const override {
    const std::shared_ptr<const FeatureModelInterface> place = place_->Learned();
    if (place != learned_place_) {
      learned_ = std::make_shared<PlaceSideFeatureModel>(place);
      learned_place_ = place;
    }
    return learned_;
  }

 private:
  SideWeightedFeatureModel side_;
  std::unique_ptr<FeatureLearnerInterface> place_;
  mutable std::shared_ptr<const FeatureModelInterface> learned_place_;
  mutable std::shared_ptr<const FeatureModelInterface> learned_;
};

}  // namespace

PlaceSideFeatureModel::PlaceSideFeatureModel() : place_(std::make_shared<PlaceFeatureModel>()) {}

PlaceSideFeatureModel::PlaceSideFeatureModel(std::shared_ptr<const FeatureModelInterface> place)
    : place_(std::move(place)) {
  if (!place_) throw std::invalid_argument("place_side feature model needs a place model");
}

std::optional<int> PlaceSideFeatureModel::Cell(const Scan& scan) const {
  (void)scan;
  return std::nullopt;
}

std::optional<int> PlaceSideFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  (void)scan;
  (void)context;
  return std::nullopt;
}

std::string PlaceSideFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  out << side_->DescribeCell(CoarseCell(cell)) << " | ";
  const int bin = cell % kPlaceBins;
  if (bin == kNotLocalised) {
    out << "not localised";
  } else {
    out << "place node " << bin / PlaceFeatureModel::kHeadings << ", heading bin "
        << bin % PlaceFeatureModel::kHeadings;
  }
  return out.str();
}

std::unique_ptr<CellTrackerInterface> PlaceSideFeatureModel::NewTracker(const CellTable& table) const {
  return NewTracker(table, 0);
}

std::unique_ptr<CellTrackerInterface> PlaceSideFeatureModel::NewTracker(const CellTable& table,
                                                                        uint64_t seed) const {
  (void)table;
  return std::make_unique<PlaceSideTracker>(*place_, seed);
}

std::unique_ptr<FeatureLearnerInterface> PlaceSideFeatureModel::NewFeatureLearner() const {
  return std::make_unique<PlaceSideLearner>(*place_);
}

std::shared_ptr<const FeatureModelInterface> PlaceSideFeatureModel::WithLearnedText(const std::string& text) const {
  return std::make_shared<PlaceSideFeatureModel>(place_->WithLearnedText(text));
}

std::vector<FeatureModelParameter> PlaceSideFeatureModel::Parameters() const {
  std::vector<FeatureModelParameter> p = place_->Parameters();
  p.push_back({"gate_spread_mm", kGateSpreadMm});
  p.push_back({"gate_spread_deg", kGateSpreadDeg});
  return p;
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(PlaceSideFeatureModel, "place_side", 9,
                                       "side_weighted's cell x place's localised place, gated by the belief's "
                                       "spread = 92304 cells")

}  // namespace bayes_imitation
