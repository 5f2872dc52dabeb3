#ifndef BAYES_IMITATION_CORE_FEATURES_LOCALISED_TRACKER_H_
#define BAYES_IMITATION_CORE_FEATURES_LOCALISED_TRACKER_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/localisation/place_localiser.h"

namespace bayes_imitation {

// The run-time tracker of a model keyed by the place filter's estimate
// (place, config_place): the filter sees every scan, Place() reports its
// estimate, and the model says only how an estimate becomes a cell and what
// its state line adds.
class LocalisedTracker : public CellTrackerInterface {
 public:
  // The step's cell from the scan and the filter's estimate (nullopt: none).
  using CellOf = std::function<std::optional<int>(const Scan& scan, const localisation::FilterEstimate& estimate,
                                                  const localisation::PlaceMap& map)>;
  // Appends the model's part of Describe() after "place (x, y mm, theta deg)
  // +-S mm D deg" (the stream is fixed with precision 0).
  using DescribeMore = std::function<void(std::ostream& out, const localisation::FilterEstimate& estimate,
                                          const localisation::PlaceLocaliser& localiser)>;

  LocalisedTracker(std::shared_ptr<const localisation::PlaceMap> map, const localisation::FilterOptions& options,
                   uint64_t seed, CellOf cell_of, DescribeMore describe_more);

  std::optional<int> Update(const Scan& scan, const StepContext& context) override;
  std::string Describe() const override;
  std::optional<PlaceEstimate> Place() const override;
  bool PlaceUnknown() const override { return place_unknown_; }

 private:
  localisation::PlaceLocaliser localiser_;
  CellOf cell_of_;
  DescribeMore describe_more_;
  std::optional<localisation::FilterEstimate> estimate_;
  // The scan part of both models that use this tracker: whether a step
  // without an estimate would have had a cell (PlaceUnknown).
  PaperFeatureModel paper_;
  bool place_unknown_ = false;  // no estimate, and the scan has a paper cell
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_LOCALISED_TRACKER_H_
