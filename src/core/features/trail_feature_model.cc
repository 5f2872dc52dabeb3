#include "bayes_imitation/core/features/trail_feature_model.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/features/localised_tracker.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/core/features/reading.h"
#include "bayes_imitation/core/localisation/place_localiser.h"
#include "bayes_imitation/core/localisation/place_mapper.h"
#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace {

using localisation::PlaceMap;
using M = TrailFeatureModel;

// clamp(lround(v / bin), -3, 3) + 3, clamped as a double so that huge values
// never overflow; NaN counts as 0 (the centre bin).
int SymmetricBin(double v, double bin, int bins) {
  const int half = bins / 2;
  if (std::isnan(v)) return half;
  const double k = std::clamp(std::round(v / bin), -static_cast<double>(half), static_cast<double>(half));
  return static_cast<int>(k) + half;
}

// The range of bin b of a symmetric binning, e.g. "50..149" or "250.." / "..-250".
std::string RangeText(int b, double bin, int bins, int precision) {
  const int half = bins / 2;
  const double lo = (b - half - 0.5) * bin, hi = (b - half + 0.5) * bin;
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision);
  if (b == 0) {
    out << ".." << hi;
  } else if (b == bins - 1) {
    out << lo << "..";
  } else {
    out << lo << ".." << hi;
  }
  return out.str();
}

// A step the mapper has not placed yet (a run's first scans) keys the
// mapper filter's estimate when it is tight and explains the scan as well
// as the mapper asks of a converged run (docs/models.md, "trail").
constexpr double kProvisionalSpreadMm = 150.0;
constexpr double kProvisionalSpreadDeg = 10.0;
constexpr double kProvisionalWeight = 0.5;

// One learning pass: localises each taught step in the map it builds (the
// place model's mapper), then bins the place against the map so far.
class TrailLearner : public FeatureLearnerInterface {
 public:
  explicit TrailLearner(const PlaceMap& start) : mapper_(start, PlaceFeatureModel::kLaserXMm) {}

  std::optional<int> Cell(const Scan& scan, const StepContext& context) override {
    std::optional<Pose2D> place = mapper_.Observe(scan, context);
    const bool new_run = !last_run_time_s_ || context.run_time_s <= *last_run_time_s_;
    last_run_time_s_ = context.run_time_s;
    // While the mapper (re)localises within a run (after an operator's
    // takeover, whose first seconds are the most telling corrections), the
    // last place carried by the odometry increment: increments only, never
    // the odometry's frame; a new run starts unplaced.
    if (!place && !new_run && carried_ && last_odometry_ && context.odometry) {
      place = localisation::Compose(*carried_, localisation::Between(*last_odometry_, *context.odometry));
    }
    if (!place && context.odometry && !mapper_.map().nodes.empty()) {
      const localisation::FilterEstimate e = mapper_.filter().Estimate();
      if (e.spread_mm <= kProvisionalSpreadMm && e.spread_deg <= kProvisionalSpreadDeg &&
          e.cluster_weight >= kProvisionalWeight &&
          mapper_.filter().PoseLikelihood(e.pose, scan) > localisation::PlaceMapper::kConvergedLikelihood) {
        place = e.pose;
      }
    }
    carried_ = new_run && !place ? std::nullopt : place;
    last_odometry_ = context.odometry;
    if (!place) return std::nullopt;
    return M::PlaceCell(mapper_.map(), *place, scan);
  }

  void ObserveTruth(const Pose2D& world_pose) override { mapper_.ObserveTruth(world_pose); }

  std::shared_ptr<const FeatureModelInterface> Learned() const override {
    // A new instance (with a copy of the map) only when the map changed.
    if (!learned_ || learned_version_ != mapper_.version()) {
      learned_ = std::make_shared<TrailFeatureModel>(std::make_shared<PlaceMap>(mapper_.OptimisedMap()));
      learned_version_ = mapper_.version();
    }
    return learned_;
  }

 private:
  localisation::PlaceMapper mapper_;
  std::optional<Pose2D> carried_;  // the last step's place, mapped or carried
  std::optional<Pose2D> last_odometry_;
  std::optional<double> last_run_time_s_;
  mutable std::shared_ptr<const FeatureModelInterface> learned_;
  mutable int64_t learned_version_ = -1;
};

}  // namespace

TrailFeatureModel::TrailFeatureModel() : TrailFeatureModel(std::make_shared<PlaceMap>()) {}

TrailFeatureModel::TrailFeatureModel(std::shared_ptr<const PlaceMap> map) : map_(std::move(map)) {
  if (!map_) throw std::invalid_argument("trail feature model needs a map");
  // The nearest order's node distances, once (the policy compares every
  // unseen cell with every seen one when it starts).
  const size_t n = map_->nodes.size();
  node_distance_mm_.assign(n * n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      const Pose2D& p = map_->nodes[i];
      const Pose2D& q = map_->nodes[j];
      node_distance_mm_[i * n + j] =
          std::hypot(p.x_mm - q.x_mm, p.y_mm - q.y_mm) +
          PlaceMap::kHeadingWeightMmPerDeg * std::abs(localisation::NormalizeDeg(p.theta_deg - q.theta_deg));
    }
  }
}

double TrailFeatureModel::FallbackCost(int cell, int other) const {
  const TrailBins a = BinsOfCell(cell), b = BinsOfCell(other);
  double cost = kBinCostMm * std::abs(a.bearing - b.bearing) + (a.near != b.near ? kNearCostMm : 0.0);
  if (a.node == b.node) return cost;
  const size_t n = map_->nodes.size();
  if (static_cast<size_t>(a.node) >= n || static_cast<size_t>(b.node) >= n) return cost + kUnknownNodeCostMm;
  return cost + node_distance_mm_[static_cast<size_t>(a.node) * n + static_cast<size_t>(b.node)];
}

bool TrailFeatureModel::NearerCell(int cell, int x, int y) const {
  const double cx = FallbackCost(cell, x), cy = FallbackCost(cell, y);
  if (cx != cy) return cx < cy;
  return x < y;
}

int TrailFeatureModel::BearingBin(double bearing_deg) {
  return SymmetricBin(localisation::NormalizeDeg(bearing_deg), kBearingBinDeg, kBearingBins);
}

std::optional<int> TrailFeatureModel::NearClass(const Scan& scan) {
  int valid = 0;
  for (double r : scan.ranges_mm) valid += ValidReadingMm(r).has_value();
  // The paper's rule: fewer than half of the readings valid, no cell.
  if (2 * valid < kScanBeams) return std::nullopt;
  // The nearest valid reading of each sector: right, front, left.
  double nearest[3] = {kMaxRangeMm, kMaxRangeMm, kMaxRangeMm};
  for (int i = 0; i < kScanBeams; ++i) {
    const std::optional<double> r = ValidReadingMm(scan.ranges_mm[static_cast<size_t>(i)]);
    if (!r) continue;
    const int sector = i < kFrontFirstBeam ? 0 : i <= kFrontLastBeam ? 1 : 2;
    nearest[sector] = std::min(nearest[sector], *r);
  }
  if (nearest[1] < kFrontNearMm) return 1;
  const bool right = nearest[0] < kSideNearMm, left = nearest[2] < kSideNearMm;
  if (left && (!right || nearest[2] <= nearest[0])) return 2;
  if (right) return 3;
  return 0;
}

std::optional<TrailFeatureModel::TrailBins> TrailFeatureModel::BinsOf(const PlaceMap& map, const Pose2D& place,
                                                                      int near) {
  const int node = map.NearestNode(place);
  if (node < 0) return std::nullopt;
  const Pose2D& n = map.nodes[static_cast<size_t>(node)];
  // The point one node spacing ahead of the node along its taught heading,
  // in the robot's frame: its bearing is where the trail leads from here.
  const double a = n.theta_deg * M_PI / 180.0;
  const Pose2D ahead{n.x_mm + kAheadMm * std::cos(a), n.y_mm + kAheadMm * std::sin(a), 0.0};
  const Pose2D rel = localisation::Between(place, ahead);
  const double bearing_deg = std::atan2(rel.y_mm, rel.x_mm) * 180.0 / M_PI;
  return TrailBins{node, BearingBin(bearing_deg), near};
}

int TrailFeatureModel::CellOf(const TrailBins& b) {
  return kBearingBins * (kNearClasses * b.node + b.near) + b.bearing;
}

TrailFeatureModel::TrailBins TrailFeatureModel::BinsOfCell(int cell) {
  TrailBins b;
  b.bearing = cell % kBearingBins;
  b.near = cell / kBearingBins % kNearClasses;
  b.node = cell / (kBearingBins * kNearClasses);
  return b;
}

std::optional<int> TrailFeatureModel::PlaceCell(const PlaceMap& map, const Pose2D& place, const Scan& scan) {
  const std::optional<int> near = NearClass(scan);
  if (!near) return std::nullopt;
  const std::optional<TrailBins> bins = BinsOf(map, place, *near);
  if (!bins) return std::nullopt;
  return CellOf(*bins);
}

std::optional<int> TrailFeatureModel::Cell(const Scan& scan) const {
  (void)scan;
  return std::nullopt;
}

std::optional<int> TrailFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  (void)scan;
  (void)context;
  return std::nullopt;
}

std::string TrailFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  const TrailBins b = BinsOfCell(cell);
  out << "node " << b.node;
  if (b.node < static_cast<int>(map_->nodes.size())) {
    const Pose2D& n = map_->nodes[static_cast<size_t>(b.node)];
    out << std::fixed << std::setprecision(0) << " at (" << n.x_mm << ", " << n.y_mm << " mm, " << n.theta_deg
        << " deg)";
  }
  static const char* const kNearNames[kNearClasses] = {"clear", "front near", "left near", "right near"};
  out << ", trail ahead at " << RangeText(b.bearing, kBearingBinDeg, kBearingBins, 0) << " deg, "
      << kNearNames[b.near];
  return out.str();
}

std::unique_ptr<CellTrackerInterface> TrailFeatureModel::NewTracker(const CellTable& table) const {
  return NewTracker(table, 0);
}

std::unique_ptr<CellTrackerInterface> TrailFeatureModel::NewTracker(const CellTable& table, uint64_t seed) const {
  (void)table;
  // The same filter and seed constant as place's tracker: the same draws.
  return std::make_unique<LocalisedTracker>(
      map_, PlaceFeatureModel::RunFilterOptions(), seed ^ 0x9e3779b97f4a7c15ULL,
      [](const Scan& scan, const localisation::FilterEstimate& e, const PlaceMap& map) {
        return PlaceCell(map, e.pose, scan);
      },
      [](std::ostream& out, const localisation::FilterEstimate& e, const localisation::PlaceLocaliser&) {
        out << ", mode weight " << std::setprecision(2) << e.cluster_weight;
      });
}

std::unique_ptr<FeatureLearnerInterface> TrailFeatureModel::NewFeatureLearner() const {
  return std::make_unique<TrailLearner>(*map_);
}

std::string TrailFeatureModel::LearnedText() const {
  if (map_->nodes.empty() && map_->field.empty()) return "";
  return map_->ToText();
}

std::shared_ptr<const FeatureModelInterface> TrailFeatureModel::WithLearnedText(const std::string& text) const {
  return std::make_shared<TrailFeatureModel>(std::make_shared<PlaceMap>(PlaceMap::FromText(text)));
}

std::vector<FeatureModelParameter> TrailFeatureModel::Parameters() const {
  return {{"nodes", kNodes},
          {"ahead_mm", kAheadMm},
          {"bearing_bins", kBearingBins},
          {"bearing_bin_deg", kBearingBinDeg},
          {"near_classes", kNearClasses},
          {"front_near_mm", kFrontNearMm},
          {"side_near_mm", kSideNearMm},
          {"front_first_beam", kFrontFirstBeam},
          {"front_last_beam", kFrontLastBeam},
          {"bin_cost_mm", kBinCostMm},
          {"near_cost_mm", kNearCostMm},
          {"laser_x_mm", PlaceFeatureModel::kLaserXMm}};
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(TrailFeatureModel, "trail", 11,
                                       "the place in the taught trail's frame: nearest taught pose x bearing of "
                                       "the trail ahead x what is near = 4608 cells")

}  // namespace bayes_imitation
