#include "bayes_imitation/core/features/config_place_feature_model.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/features/localised_tracker.h"
#include "bayes_imitation/core/localisation/place_localiser.h"
#include "bayes_imitation/core/localisation/place_mapper.h"
#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace {

using localisation::PlaceMap;

// clamp(floor((v + 6500) / 1000), 0, last), clamped as a double so that huge
// values never overflow the int.
int DistanceBin(double v_mm, int last) {
  const double bin = std::floor((v_mm + ConfigPlaceFeatureModel::kOffsetMm) / ConfigPlaceFeatureModel::kBinMm);
  return static_cast<int>(std::clamp(bin, 0.0, static_cast<double>(last)));
}

// "-1500..-501", the first bin "..-5501" and the last "5500..".
std::string RangeText(int bin, int last) {
  const int from = bin * static_cast<int>(ConfigPlaceFeatureModel::kBinMm) -
                   static_cast<int>(ConfigPlaceFeatureModel::kOffsetMm);
  const int to = from + static_cast<int>(ConfigPlaceFeatureModel::kBinMm) - 1;
  if (bin == 0) return ".." + std::to_string(to);
  if (bin == last) return std::to_string(from) + "..";
  return std::to_string(from) + ".." + std::to_string(to);
}

// The cell of a step: the paper cell x the pose bin (or "not known").
std::optional<int> CellOf(const PaperFeatureModel& paper, const Scan& scan, const std::optional<Pose2D>& place) {
  const std::optional<int> p = paper.Cell(scan);
  if (!p) return std::nullopt;
  const std::optional<int> pose = place ? ConfigPlaceFeatureModel::PoseBin(*place) : std::nullopt;
  return ConfigPlaceFeatureModel::kPoseBins * *p + pose.value_or(ConfigPlaceFeatureModel::kUnplaced);
}

// One learning pass: the place model's map builder; a step whose run is not
// localised yet teaches the "place not known" bin.
class ConfigPlaceLearner : public FeatureLearnerInterface {
 public:
  explicit ConfigPlaceLearner(const PlaceMap& start) : mapper_(start, PlaceFeatureModel::kLaserXMm) {}

  std::optional<int> Cell(const Scan& scan, const StepContext& context) override {
    if (!context.odometry) return std::nullopt;
    return CellOf(paper_, scan, mapper_.Observe(scan, context));
  }

  void ObserveTruth(const Pose2D& world_pose) override { mapper_.ObserveTruth(world_pose); }

  std::shared_ptr<const FeatureModelInterface> Learned() const override {
    // A new instance (with a copy of the map) only when the map changed.
    if (!learned_ || learned_version_ != mapper_.version()) {
      learned_ = std::make_shared<ConfigPlaceFeatureModel>(
          std::make_shared<PlaceFeatureModel>(std::make_shared<PlaceMap>(mapper_.OptimisedMap())));
      learned_version_ = mapper_.version();
    }
    return learned_;
  }

 private:
  PaperFeatureModel paper_;
  localisation::PlaceMapper mapper_;
  mutable std::shared_ptr<const FeatureModelInterface> learned_;
  mutable int64_t learned_version_ = -1;
};

}  // namespace

ConfigPlaceFeatureModel::ConfigPlaceFeatureModel() : place_(std::make_shared<PlaceFeatureModel>()) {}

ConfigPlaceFeatureModel::ConfigPlaceFeatureModel(std::shared_ptr<const PlaceFeatureModel> place)
    : place_(std::move(place)) {
  if (!place_) throw std::invalid_argument("config_place feature model needs a place model");
}

std::optional<int> ConfigPlaceFeatureModel::PoseBin(const Pose2D& place) {
  if (!std::isfinite(place.x_mm) || !std::isfinite(place.y_mm) || !std::isfinite(place.theta_deg)) {
    return std::nullopt;
  }
  const int xb = DistanceBin(place.x_mm, kXBins - 1);
  const int yb = DistanceBin(place.y_mm, kYBins - 1);
  // As config: fmod by a full turn keeps lround in range and the sign.
  const long step = std::lround(std::fmod(place.theta_deg, 360.0) / 90.0);
  const int hb = static_cast<int>((step % kHeadings + kHeadings) % kHeadings);
  return kYBins * kHeadings * xb + kHeadings * yb + hb;
}

bool ConfigPlaceFeatureModel::Confident(double spread_mm, double spread_deg, double cluster_weight) {
  // Written so that a NaN is never confident.
  return spread_mm <= kGateSpreadMm && spread_deg <= kGateSpreadDeg && cluster_weight >= kGateClusterWeight;
}

std::optional<int> ConfigPlaceFeatureModel::Cell(const Scan& scan) const {
  (void)scan;
  return std::nullopt;
}

std::optional<int> ConfigPlaceFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  (void)scan;
  (void)context;
  return std::nullopt;
}

std::string ConfigPlaceFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  static const char* const kHeadingNames[kHeadings] = {"+x", "+y", "-x", "-y"};
  const int pose = cell % kPoseBins;
  out << paper_->DescribeCell(CoarseCell(cell)) << " | ";
  if (pose == kUnplaced) {
    out << "place not known";
    return out.str();
  }
  const int xb = pose / (kYBins * kHeadings), yb = pose / kHeadings % kYBins, hb = pose % kHeadings;
  out << "taught x " << RangeText(xb, kXBins - 1) << " mm, y " << RangeText(yb, kYBins - 1) << " mm, heading "
      << kHeadingNames[hb];
  return out.str();
}

std::unique_ptr<CellTrackerInterface> ConfigPlaceFeatureModel::NewTracker(const CellTable& table) const {
  return NewTracker(table, 0);
}

std::unique_ptr<CellTrackerInterface> ConfigPlaceFeatureModel::NewTracker(const CellTable& table,
                                                                          uint64_t seed) const {
  (void)table;
  // Apart from the policy's own generator, which draws from the same seed
  // (the same constant as place's tracker: the same filter draws).
  return std::make_unique<LocalisedTracker>(
      place_->shared_map(), PlaceFeatureModel::RunFilterOptions(), seed ^ 0x9e3779b97f4a7c15ULL,
      [paper = PaperFeatureModel()](const Scan& scan, const localisation::FilterEstimate& e, const PlaceMap&) {
        const bool confident = Confident(e.spread_mm, e.spread_deg, e.cluster_weight);
        return CellOf(paper, scan, confident ? std::optional<Pose2D>(e.pose) : std::nullopt);
      },
      [](std::ostream& out, const localisation::FilterEstimate& e, const localisation::PlaceLocaliser&) {
        out << ", mode weight " << std::setprecision(2) << e.cluster_weight;
        if (!Confident(e.spread_mm, e.spread_deg, e.cluster_weight)) out << " (too wide: place not known)";
      });
}

std::unique_ptr<FeatureLearnerInterface> ConfigPlaceFeatureModel::NewFeatureLearner() const {
  return std::make_unique<ConfigPlaceLearner>(place_->map());
}

std::shared_ptr<const FeatureModelInterface> ConfigPlaceFeatureModel::WithLearnedText(
    const std::string& text) const {
  return std::make_shared<ConfigPlaceFeatureModel>(
      std::make_shared<PlaceFeatureModel>(std::make_shared<PlaceMap>(PlaceMap::FromText(text))));
}

std::vector<FeatureModelParameter> ConfigPlaceFeatureModel::Parameters() const {
  return {{"x_bins", kXBins},
          {"y_bins", kYBins},
          {"headings", kHeadings},
          {"bin_mm", kBinMm},
          {"offset_mm", kOffsetMm},
          {"gate_spread_mm", kGateSpreadMm},
          {"gate_spread_deg", kGateSpreadDeg},
          {"gate_cluster_weight", kGateClusterWeight},
          {"laser_x_mm", PlaceFeatureModel::kLaserXMm}};
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(ConfigPlaceFeatureModel, "config_place", 10,
                                       "config's cells with the pose from the place filter = 121860 cells")

}  // namespace bayes_imitation
