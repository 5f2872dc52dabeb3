#include "bayes_imitation/core/features/localised_tracker.h"

#include <sstream>
#include <utility>

namespace bayes_imitation {

LocalisedTracker::LocalisedTracker(std::shared_ptr<const localisation::PlaceMap> map,
                                   const localisation::FilterOptions& options, uint64_t seed, CellOf cell_of,
                                   DescribeMore describe_more)
    : localiser_(std::move(map), options, seed),
      cell_of_(std::move(cell_of)),
      describe_more_(std::move(describe_more)) {}

std::optional<int> LocalisedTracker::Update(const Scan& scan, const StepContext& context) {
  // The filter sees every scan, also those without a cell.
  estimate_ = localiser_.Update(scan, context.odometry);
  place_unknown_ = false;
  if (!estimate_) {
    place_unknown_ = paper_.Cell(scan).has_value();
    return std::nullopt;
  }
  return cell_of_(scan, *estimate_, localiser_.map());
}

std::string LocalisedTracker::Describe() const {
  if (!estimate_) return "place unknown";
  std::ostringstream out;
  out.precision(0);
  out << std::fixed << "place (" << estimate_->pose.x_mm << ", " << estimate_->pose.y_mm << " mm, "
      << estimate_->pose.theta_deg << " deg) +-" << estimate_->spread_mm << " mm " << estimate_->spread_deg
      << " deg";
  describe_more_(out, *estimate_, localiser_);
  return out.str();
}

std::optional<PlaceEstimate> LocalisedTracker::Place() const {
  if (!estimate_) return std::nullopt;
  return localisation::PlaceEstimateOf(*estimate_, localiser_.map());
}

}  // namespace bayes_imitation
