#ifndef BAYES_IMITATION_CORE_FEATURES_TRAIL_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_TRAIL_FEATURE_MODEL_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/localisation/particle_filter.h"
#include "bayes_imitation/core/localisation/place_map.h"

namespace bayes_imitation {

// Cells in the frame of the taught trail (docs/models.md, "trail"). The
// place comes from the laser as in `place` (its map, learning pass and
// filter: PlaceMapper, PlaceLocaliser); the cell says where the robot is
// relative to what was taught there:
//   n: the nearest taught pose (PlaceMap::NearestNode; a node is a taught
//      pose with the taught direction of travel there, 400 mm apart);
//   b: the bearing, in the robot's frame, of the point one node spacing
//      (400 mm) ahead of the node along its taught heading: where the trail
//      leads from here; b = clamp(lround(bearing / 10), -4, 4) + 4 (halves
//      away from zero; the outer bins open beyond +-35 degrees);
//   k: what is near (valid readings; the sectors of side_weighted): 1 front
//      near (beams 40..120, -40..40 degrees, below 350 mm: where the
//      operator backs up), else 2 left near / 3 right near (beams 121..160 /
//      0..39 below 250 mm, the nearer side), else 0 clear.
// cell = 9 (4 n + k) + b: 128 x 4 x 9 = 4608 cells. The cell needs no paper
// cell: the lateral offset and the heading error combine into one bearing,
// so a cell is dense where the taught runs went. No coarse model: an unseen
// cell draws from the nearest seen one by FallbackCost (the same node and
// class first, then the nearest bearing bins and nodes), which is the
// back-off from (n, k, b) to (n, k) and then to the neighbouring nodes.
class TrailFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kNodes = localisation::PlaceMap::kMaxNodes;  // 128
  static constexpr double kAheadMm = localisation::PlaceMap::kNodeSpacingMm;
  static constexpr int kBearingBins = 9;
  static constexpr double kBearingBinDeg = 10.0;
  static constexpr int kNearClasses = 4;  // 0 clear, 1 front near, 2 left near, 3 right near
  static constexpr double kFrontNearMm = 350.0;
  static constexpr double kSideNearMm = 250.0;
  static constexpr int kFrontFirstBeam = 40;  // -40 deg
  static constexpr int kFrontLastBeam = 120;  // +40 deg
  static constexpr int kCells = kNodes * kNearClasses * kBearingBins;  // 4608
  // The `nearest` fallback's costs, in mm of node distance (PlaceMap's
  // |dxy| + 10 mm/deg |dtheta| between the nodes): one bearing bin, another
  // near class; a node the map does not have.
  static constexpr double kBinCostMm = 150.0;
  static constexpr double kNearCostMm = 600.0;
  static constexpr double kUnknownNodeCostMm = 1e6;

  // The trail coordinates of one place relative to its nearest node.
  struct TrailBins {
    int node = 0;
    int bearing = 0;  // 0..8; 4: the trail ahead within +-5 deg of straight ahead
    int near = 0;     // 0 clear, 1 front, 2 left, 3 right near
  };

  // Nothing learned yet: an empty map.
  TrailFeatureModel();
  // With a learned map; throws std::invalid_argument for a null one.
  explicit TrailFeatureModel(std::shared_ptr<const localisation::PlaceMap> map);

  // clamp(lround(bearing / 10), -4, 4) + 4 of a bearing in degrees (any
  // value, normalised first; NaN -> 4).
  static int BearingBin(double bearing_deg);
  // The near class k of a scan; nullopt when fewer than half of its
  // readings are valid (no cell, as the paper's rule).
  static std::optional<int> NearClass(const Scan& scan);
  // The bins of `place` (taught frame) with near class `near`; nullopt
  // when the map has no nodes.
  static std::optional<TrailBins> BinsOf(const localisation::PlaceMap& map, const Pose2D& place, int near);
  static int CellOf(const TrailBins& bins);
  static TrailBins BinsOfCell(int cell);
  // The cell of a scan at `place`; nullopt without a near class or nodes.
  static std::optional<int> PlaceCell(const localisation::PlaceMap& map, const Pose2D& place, const Scan& scan);

  std::string Name() const override { return "trail"; }
  int CellCount() const override { return kCells; }
  // Always nullopt: the place needs the filter (NewTracker) or the learning
  // pass (NewFeatureLearner).
  std::optional<int> Cell(const Scan& scan) const override;
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "node 7 at (1200, -300 mm, -90 deg), trail ahead at 5..15 deg, left near".
  std::string DescribeCell(int cell) const override;

  // The policy's `nearest` fallback order: by FallbackCost, ties to the smaller cell.
  bool NearerCell(int cell, int x, int y) const override;
  // How far cell `other` is from `cell`: the distance of their nodes +
  // 150 mm per bearing bin + 600 mm for another near class.
  double FallbackCost(int cell, int other) const;
  bool NeedsOdometry() const override { return true; }

  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table) const override;
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table, uint64_t seed) const override;
  std::unique_ptr<FeatureLearnerInterface> NewFeatureLearner() const override;
  bool HasFeatureLearner() const override { return true; }
  std::string LearnedText() const override;
  std::shared_ptr<const FeatureModelInterface> WithLearnedText(const std::string& text) const override;
  std::vector<FeatureModelParameter> Parameters() const override;

  const localisation::PlaceMap& map() const { return *map_; }

 private:
  std::shared_ptr<const localisation::PlaceMap> map_;
  std::vector<double> node_distance_mm_;  // nodes x nodes, row-major
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_TRAIL_FEATURE_MODEL_H_
