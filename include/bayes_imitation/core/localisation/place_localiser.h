#ifndef BAYES_IMITATION_CORE_LOCALISATION_PLACE_LOCALISER_H_
#define BAYES_IMITATION_CORE_LOCALISATION_PLACE_LOCALISER_H_

#include <cstdint>
#include <memory>
#include <optional>

#include "bayes_imitation/core/features/place_estimate.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/localisation/particle_filter.h"
#include "bayes_imitation/core/localisation/place_map.h"

namespace bayes_imitation {
namespace localisation {

// The run-time localisation of one run in a learned map (docs/models.md,
// "place"): Monte Carlo localisation on the odometry increments. The run
// starts from the taught run starts (most particles) and the taught poses;
// when the scans stop matching (a kidnap, a lift) amcl's recovery injects
// particles at the taught poses with their taught headings, never uniformly:
// in a point-symmetric world a uniform injection lets the 180-degree twin win.
class PlaceLocaliser {
 public:
  static constexpr double kStartShare = 1.0;
  // For the first scans of a run recovery also draws from the taught starts
  // only: the start prior is what tells a pose from its twin.
  static constexpr int kStartScans = 30;  // of the first cloud, around the taught starts
  static constexpr double kStartSdMm = 300.0;
  static constexpr double kStartSdDeg = 45.0;

  // Throws std::invalid_argument for a null map.
  PlaceLocaliser(std::shared_ptr<const PlaceMap> map, const FilterOptions& options, uint64_t seed);

  // One scan with the odometry reading at it; nullopt without odometry or
  // when the map has no taught poses.
  std::optional<FilterEstimate> Update(const Scan& scan, const std::optional<Pose2D>& odometry);

  const ParticleFilter& filter() const { return filter_; }
  const PlaceMap& map() const { return *map_; }

 private:
  std::shared_ptr<const PlaceMap> map_;
  ParticleFilter filter_;
  std::optional<Pose2D> last_odometry_;
  int scans_ = 0;
};

// The filter's estimate as the trackers report it (CellTrackerInterface::
// Place()): pose and spread in the taught frame, and in the world frame when
// the map knows where its taught frame lies (an anchor from simulator teaching).
PlaceEstimate PlaceEstimateOf(const FilterEstimate& estimate, const PlaceMap& map);

}  // namespace localisation
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LOCALISATION_PLACE_LOCALISER_H_
