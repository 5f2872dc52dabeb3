#include "bayes_imitation/core/features/place_feature_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

// One learning pass: localises each taught step in the map it builds.
class PlaceLearner : public FeatureLearnerInterface {
 public:
  explicit PlaceLearner(const PlaceMap& start) : mapper_(start, PlaceFeatureModel::kLaserXMm) {}

  std::optional<int> Cell(const Scan& scan, const StepContext& context) override {
    const std::optional<Pose2D> place = mapper_.Observe(scan, context);
    const std::optional<int> paper = paper_.Cell(scan);
    // A scan with too few readings has no cell whatever the place.
    place_unknown_ = !place && paper;
    if (!place || !paper) return std::nullopt;
    return PlaceFeatureModel::PlaceCell(mapper_.map(), *place, *paper);
  }

  void ObserveTruth(const Pose2D& world_pose) override { mapper_.ObserveTruth(world_pose); }
  bool PlaceUnknown() const override { return place_unknown_; }

  std::shared_ptr<const FeatureModelInterface> Learned() const override {
    // A new instance (with a copy of the map) only when the map changed.
    if (!learned_ || learned_version_ != mapper_.version()) {
      learned_ = std::make_shared<PlaceFeatureModel>(std::make_shared<PlaceMap>(mapper_.OptimisedMap()));
      learned_version_ = mapper_.version();
    }
    return learned_;
  }

 private:
  PaperFeatureModel paper_;
  localisation::PlaceMapper mapper_;
  bool place_unknown_ = false;
  mutable std::shared_ptr<const FeatureModelInterface> learned_;
  mutable int64_t learned_version_ = -1;
};

}  // namespace

namespace {
const char* const kHeadingNames[PlaceFeatureModel::kHeadings] = {"<= -60", "-60..-20", "-20..20", "20..60",
                                                                   ">= 60"};
}  // namespace

PlaceFeatureModel::PlaceFeatureModel() : map_(std::make_shared<PlaceMap>()) {}

PlaceFeatureModel::PlaceFeatureModel(std::shared_ptr<const PlaceMap> map) : map_(std::move(map)) {
  if (!map_) throw std::invalid_argument("place feature model needs a map");
}

localisation::FilterOptions PlaceFeatureModel::RunFilterOptions() {
  localisation::FilterOptions o;
  o.laser_x_mm = kLaserXMm;
  // KLD sampling: a converged cloud needs far fewer than the 200 particles
  // of a spread one (the decision's cost is about proportional to them).
  o.min_particles = kMinRunParticles;
  return o;
}

int PlaceFeatureModel::HeadingBin(double relative_deg) {
  const double rel = localisation::NormalizeDeg(relative_deg);
  const long k = std::lround(rel / kHeadingBinDeg);
  return static_cast<int>(std::clamp(k, -2L, 2L)) + 2;
}

std::optional<int> PlaceFeatureModel::PlaceCell(const PlaceMap& map, const Pose2D& place, int paper_cell) {
  const int node = map.NearestNode(place);
  if (node < 0) return std::nullopt;
  const int h = HeadingBin(place.theta_deg - map.nodes[static_cast<size_t>(node)].theta_deg);
  return kPlaceBins * paper_cell + kHeadings * node + h;
}

std::optional<int> PlaceFeatureModel::Cell(const Scan& scan) const {
  (void)scan;
  return std::nullopt;
}

std::optional<int> PlaceFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  (void)scan;
  (void)context;
  return std::nullopt;
}

std::string PlaceFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  const int bin = cell % kPlaceBins, node = bin / kHeadings, h = bin % kHeadings;
  out << paper_->DescribeCell(CoarseCell(cell)) << " | place node " << node;
  if (node < static_cast<int>(map_->nodes.size())) {
    const Pose2D& n = map_->nodes[static_cast<size_t>(node)];
    out.precision(0);
    out << std::fixed << " at (" << n.x_mm << ", " << n.y_mm << " mm, " << n.theta_deg << " deg)";
  }
  out << ", heading " << kHeadingNames[h];
  return out.str();
}

std::unique_ptr<CellTrackerInterface> PlaceFeatureModel::NewTracker(const CellTable& table) const {
  return NewTracker(table, 0);
}

std::unique_ptr<CellTrackerInterface> PlaceFeatureModel::NewTracker(const CellTable& table, uint64_t seed) const {
  (void)table;
  // Apart from the policy's own generator, which draws from the same seed.
  return std::make_unique<LocalisedTracker>(
      map_, RunFilterOptions(), seed ^ 0x9e3779b97f4a7c15ULL,
      [paper = PaperFeatureModel()](const Scan& scan, const localisation::FilterEstimate& e,
                                    const PlaceMap& map) -> std::optional<int> {
        const std::optional<int> cell = paper.Cell(scan);
        if (!cell) return std::nullopt;
        return PlaceCell(map, e.pose, *cell);
      },
      [](std::ostream& out, const localisation::FilterEstimate&, const localisation::PlaceLocaliser& localiser) {
        out << ", scan likelihood " << std::setprecision(2) << localiser.filter().last_likelihood();
      });
}

std::unique_ptr<FeatureLearnerInterface> PlaceFeatureModel::NewFeatureLearner() const {
  return std::make_unique<PlaceLearner>(*map_);
}

std::string PlaceFeatureModel::LearnedText() const {
  if (map_->nodes.empty() && map_->field.empty()) return "";
  return map_->ToText();
}

std::shared_ptr<const FeatureModelInterface> PlaceFeatureModel::WithLearnedText(const std::string& text) const {
  return std::make_shared<PlaceFeatureModel>(std::make_shared<PlaceMap>(PlaceMap::FromText(text)));
}

std::vector<FeatureModelParameter> PlaceFeatureModel::Parameters() const {
  return {{"nodes", kNodes},
          {"relative_headings", kHeadings},
          {"heading_bin_deg", kHeadingBinDeg},
          {"laser_x_mm", kLaserXMm}};
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(PlaceFeatureModel, "place", 7,
                                       "the paper's cell x the place in a map learned from the laser = 115200 cells")

}  // namespace bayes_imitation
