#ifndef BAYES_IMITATION_CORE_FEATURES_CONFIG_SIDE_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_CONFIG_SIDE_FEATURE_MODEL_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/side_weighted_feature_model.h"
#include "bayes_imitation/core/features/step_context.h"
#include "bayes_imitation/core/localisation/place_map.h"

namespace bayes_imitation {

// side_weighted's cell S refined by a pose bin of the wall-aligned odometry
// (docs/models.md, "config_side"). The odometry is first turned into the
// walls' frame (WallAlignedOdometry: the nearest wall axis to the run's
// start heading is +x, the heading is held on the walls), so a robot
// switched on at an angle, or one whose heading drifts, keeps its pose bins
// where teaching put them. Its origin is the odometry's (RosAria's: the
// run's start), so the squares are counted from -6.5 m, 13 x 13 of them,
// and the start lies at a square's centre:
//   xb = clamp(floor((x + 6500) / 1000), 0, 12), yb likewise,
//   hb = lround(theta / 90) mod 4 (halves away from zero),
//   pose = 52 xb + 4 yb + hb (676 bins), cell = 676 S + pose,
//   144 x 676 = 97344 cells.
// The scan part keeps the left wall's fine distance and orientation (no
// zigzag along a wall); the pose tells apart places whose scans look alike.
// Thin cells back off along a chain that keeps S at every level: first to
// (S, heading) (SideHeadingFeatureModel), then to S.
// Learning also builds place's map of the taught world (PlaceMapper, kept
// in the model file as feature_model.learned); running tracks the place in
// it beside the odometry and re-anchors the odometry's pose from it after a
// kidnap or a lift (AnchoredWallOdometry). The cells are the same with or
// without a map: a model file without one (older files) runs on the
// odometry alone.
class ConfigSideFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kSquares = 13;  // per axis
  static constexpr int kHeadings = 4;  // 0 +x, 1 +y, 2 -x, 3 -y of the wall frame
  static constexpr double kSquareMm = 1000.0;
  static constexpr double kOffsetMm = 6500.0;  // the first square starts at -6.5 m
  static constexpr int kPoseBins = kSquares * kSquares * kHeadings;
  static constexpr int kCells = SideWeightedFeatureModel::kCells * kPoseBins;

  // Nothing learned beside the CPT: no map.
  ConfigSideFeatureModel();
  // With a learned map; throws std::invalid_argument for a null one.
  explicit ConfigSideFeatureModel(std::shared_ptr<const localisation::PlaceMap> map);

  // 52 xb + 4 yb + hb of a pose in the wall frame; nullopt for a non-finite one.
  static std::optional<int> PoseBin(const Pose2D& pose);
  // The pose bins of the squares beside the pose's own towards its nearer x
  // edge, its nearer y edge and their common corner, nearest first (by the
  // distance from the pose to that square; ties: x, y, corner), heading bin
  // kept; squares off the grid (or a pose clamped into an edge square on
  // that axis) are left out. The tracker's NearCells (docs/models.md).
  static std::vector<int> NearPoseBins(const Pose2D& pose);
  // 676 S + PoseBin(pose); nullopt without a pose, a pose bin or an S.
  std::optional<int> CellAt(const Scan& scan, const std::optional<Pose2D>& pose) const;

  std::string Name() const override { return "config_side"; }
  int CellCount() const override { return kCells; }
  // Always nullopt: the cell needs the odometry.
  std::optional<int> Cell(const Scan& scan) const override;
  // A lone step (tools reading a log, no run history): the cell at
  // WallAlignedOdometry::Aligned(scan, odometry). Learning and running
  // use the run's WallAlignedOdometry (NewFeatureLearner, NewTracker).
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "LD=4 (400-499 mm) LO=parallel FD=mid RD=far | wall frame x -500..499 mm,
  // y 1500..2499 mm, heading +y".
  std::string DescribeCell(int cell) const override;

  // The first level of the back-off chain: (S, heading), 4 S + hb.
  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return heading_; }
  int CoarseCell(int cell) const override { return kHeadings * (cell / kPoseBins) + cell % kHeadings; }
  bool NeedsOdometry() const override { return true; }

  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table) const override;
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table, uint64_t seed) const override;
  std::unique_ptr<FeatureLearnerInterface> NewFeatureLearner() const override;
  bool HasFeatureLearner() const override { return true; }
  // The map's text ("" without a map), and back.
  std::string LearnedText() const override;
  std::shared_ptr<const FeatureModelInterface> WithLearnedText(const std::string& text) const override;
  // Unchanged by the map (the same as before it), so older model files load.
  std::vector<FeatureModelParameter> Parameters() const override;

  const localisation::PlaceMap& map() const { return *map_; }

 private:
  std::shared_ptr<const SideWeightedFeatureModel> side_ = std::make_shared<SideWeightedFeatureModel>();
  std::shared_ptr<const FeatureModelInterface> heading_;
  std::shared_ptr<const localisation::PlaceMap> map_;
};

// config_side's back-off level between it and side_weighted (not
// registered: it is reached only through config_side's Coarse()): S and
// the wall-frame heading alone, cell = 4 S + hb, 576 cells.
class SideHeadingFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kCells = SideWeightedFeatureModel::kCells * ConfigSideFeatureModel::kHeadings;

  std::string Name() const override { return "side_heading"; }
  int CellCount() const override { return kCells; }
  std::optional<int> Cell(const Scan& scan) const override;
  std::string DescribeCell(int cell) const override;
  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return side_; }
  int CoarseCell(int cell) const override { return cell / ConfigSideFeatureModel::kHeadings; }

 private:
  std::shared_ptr<const SideWeightedFeatureModel> side_ = std::make_shared<SideWeightedFeatureModel>();
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_CONFIG_SIDE_FEATURE_MODEL_H_
