#ifndef BAYES_IMITATION_CORE_FEATURES_PLACE_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_PLACE_FEATURE_MODEL_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/localisation/particle_filter.h"
#include "bayes_imitation/core/localisation/place_map.h"

namespace bayes_imitation {

// The paper's cell refined by the robot's place, estimated from the laser in
// a map learned from the teaching data (docs/models.md, "place"). The place
// bin is the nearest taught pose (node, at most 128) and the heading
// relative to that node's taught heading in 40-degree bins (+-20 degrees
// around 0, +-20..60, beyond): cell = 640 P + 5 node + h, 180 x 640 = 115200
// cells; backs off to the paper cell, which every level keeps (a level
// without it collided in 80-100 % of an earlier prototype's runs). Learning
// builds the map (localisation::PlaceMapper); running tracks the place with
// a particle filter on the odometry increments (PlaceTracker), so the
// odometry's origin never matters.
class PlaceFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kNodes = localisation::PlaceMap::kMaxNodes;  // 128
  static constexpr int kHeadings = 5;
  static constexpr double kHeadingBinDeg = 40.0;
  static constexpr int kPlaceBins = kNodes * kHeadings;  // 640
  static constexpr int kCells = PaperFeatureModel::kCells * kPlaceBins;
  // Where the laser sits forward of the base's centre: the URG joint of
  // urdf/p3dx.urdf (the core reads no URDF). A model parameter, so a model
  // file says which mount its map was built with.
  static constexpr double kLaserXMm = 100.0;
  // The run-time filter's smallest cloud (KLD sampling, FilterOptions::min_particles).
  static constexpr int kMinRunParticles = 50;

  // Nothing learned yet: an empty map.
  PlaceFeatureModel();
  // With a learned map; throws std::invalid_argument for a null one.
  explicit PlaceFeatureModel(std::shared_ptr<const localisation::PlaceMap> map);

  // h = clamp(lround(relative / 40), -2, 2) + 2 for the heading relative to
  // the node's (degrees, any value; halves away from zero).
  static int HeadingBin(double relative_deg);
  // 640 P + 5 node + h of a place in `map`; nullopt when it has no nodes.
  static std::optional<int> PlaceCell(const localisation::PlaceMap& map, const Pose2D& place, int paper_cell);
  // The run-time filter's options (the laser mount above); the models that
  // localise in this model's map (config_place) use the same.
  static localisation::FilterOptions RunFilterOptions();

  std::string Name() const override { return "place"; }
  int CellCount() const override { return kCells; }
  // Always nullopt: the place needs the filter (NewTracker) or the learning
  // pass (NewFeatureLearner).
  std::optional<int> Cell(const Scan& scan) const override;
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "D=3 A=15 (cones 3,0) | place node 7 at (1200, -300 mm, -90 deg), heading -20..20".
  std::string DescribeCell(int cell) const override;

  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return paper_; }
  int CoarseCell(int cell) const override { return cell / kPlaceBins; }
  bool NeedsOdometry() const override { return true; }

  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table) const override;
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table, uint64_t seed) const override;
  std::unique_ptr<FeatureLearnerInterface> NewFeatureLearner() const override;
  bool HasFeatureLearner() const override { return true; }
  std::string LearnedText() const override;
  std::shared_ptr<const FeatureModelInterface> WithLearnedText(const std::string& text) const override;
  std::vector<FeatureModelParameter> Parameters() const override;

  const localisation::PlaceMap& map() const { return *map_; }
  const std::shared_ptr<const localisation::PlaceMap>& shared_map() const { return map_; }

 private:
  std::shared_ptr<const PaperFeatureModel> paper_ = std::make_shared<PaperFeatureModel>();
  std::shared_ptr<const localisation::PlaceMap> map_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_PLACE_FEATURE_MODEL_H_
