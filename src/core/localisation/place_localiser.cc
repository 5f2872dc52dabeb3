#include "bayes_imitation/core/localisation/place_localiser.h"

#include <stdexcept>
#include <utility>
#include <vector>

#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace localisation {
namespace {

const LikelihoodField* FieldOf(const std::shared_ptr<const PlaceMap>& map) {
  if (!map) throw std::invalid_argument("place localiser needs a map");
  return &map->field;
}

}  // namespace

PlaceLocaliser::PlaceLocaliser(std::shared_ptr<const PlaceMap> map, const FilterOptions& options, uint64_t seed)
    : map_(std::move(map)), filter_(FieldOf(map_), options, seed) {}

std::optional<FilterEstimate> PlaceLocaliser::Update(const Scan& scan, const std::optional<Pose2D>& odometry) {
  if (!odometry || map_->nodes.empty()) return std::nullopt;
  if (!last_odometry_) {
    const std::vector<Pose2D>& starts = map_->starts.empty() ? map_->nodes : map_->starts;
    const int n = filter_.options().particles;
    const int from_starts = static_cast<int>(kStartShare * n);
    std::vector<Pose2D> poses;
    for (int i = 0; i < n; ++i) {
      if (i < from_starts) {
        poses.push_back(filter_.Jitter(starts[static_cast<size_t>(i) % starts.size()], kStartSdMm, kStartSdDeg));
      } else {
        poses.push_back(filter_.Jitter(map_->nodes[static_cast<size_t>(i) % map_->nodes.size()],
                                       filter_.options().prior_sd_mm, filter_.options().prior_sd_deg));
      }
    }
    filter_.Reset(poses, false);
  } else {
    filter_.Predict(Between(*last_odometry_, *odometry));
  }
  last_odometry_ = *odometry;
  const bool starting = ++scans_ <= kStartScans && !map_->starts.empty();
  if (starting) {
    filter_.Correct(scan, map_->starts, kStartSdMm, kStartSdDeg);
  } else {
    filter_.Correct(scan, map_->nodes);
  }
  return filter_.Estimate();
}

PlaceEstimate PlaceEstimateOf(const FilterEstimate& estimate, const PlaceMap& map) {
  PlaceEstimate p;
  p.pose = estimate.pose;
  p.spread_mm = estimate.spread_mm;
  p.spread_deg = estimate.spread_deg;
  if (map.anchor) p.world = Compose(*map.anchor, p.pose);
  return p;
}

}  // namespace localisation
}  // namespace bayes_imitation
