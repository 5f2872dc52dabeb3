// The wall-following refinements of docs/models.md ("config_side",
// "place_side") against hand computation: side_weighted's cell (its worked
// examples in docs/side_weighted_model.md) times a pose or place bin.
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "left_wall_scans.h"

#include "bayes_imitation/core/features/config_side_feature_model.h"
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/features/place_feature_model.h"
#include "bayes_imitation/core/features/place_side_feature_model.h"
#include "bayes_imitation/core/features/side_weighted_feature_model.h"
#include "bayes_imitation/core/learning/cell_table.h"

namespace bayes_imitation {
namespace {

StepContext At(double x, double y, double theta) {
  StepContext c;
  c.odometry = Pose2D{x, y, theta};
  return c;
}

// ---------------------------------------------------------------- config_side

TEST(ConfigSideFeatureModelTest, NameCountCoarse) {
  const ConfigSideFeatureModel model;
  EXPECT_EQ(model.Name(), "config_side");
  EXPECT_EQ(model.CellCount(), 97344);  // 144 * 13 * 13 * 4
  EXPECT_TRUE(model.NeedsOdometry());
  // The chain: (S, heading) = 4 S + hb, then S.
  ASSERT_NE(model.Coarse(), nullptr);
  EXPECT_EQ(model.Coarse()->Name(), "side_heading");
  EXPECT_EQ(model.Coarse()->CellCount(), 576);
  ASSERT_NE(model.Coarse()->Coarse(), nullptr);
  EXPECT_EQ(model.Coarse()->Coarse()->Name(), "side_weighted");
  EXPECT_EQ(model.Coarse()->Coarse()->Coarse(), nullptr);
  // 59258 = 676 * 87 + 446, pose 446 = 52 * 8 + 4 * 7 + 2: 4 * 87 + 2 = 350, then 87.
  EXPECT_EQ(model.CoarseCell(59258), 350);
  EXPECT_EQ(model.Coarse()->CoarseCell(350), 87);
  // 93059 = 676 * 137 + 447 (hb 3): 4 * 137 + 3 = 551.
  EXPECT_EQ(model.CoarseCell(93059), 551);
  EXPECT_EQ(model.CoarseCell(675), 3);       // S 0, the last pose bin (hb 3)
  EXPECT_EQ(model.CoarseCell(97343), 575);   // S 143, pose 675
  EXPECT_EQ(model.Coarse()->CoarseCell(575), 143);
  EXPECT_EQ(CreateFeatureModel("config_side")->Name(), "config_side");
  EXPECT_FALSE(model.Parameters().empty());
}

TEST(ConfigSideFeatureModelTest, HandComputedCells) {
  const ConfigSideFeatureModel model;
  // A lone step: the wall frame of that scan alone (WallAlignedOdometry::Aligned).
  // S = 137 (no readings, no wall: the odometry as it is); x 1500, y 500,
  // -90 deg: xb = floor(8000 / 1000) = 8, yb = floor(7000 / 1000) = 7, hb 3:
  // 52 * 8 + 4 * 7 + 3 = 447; 676 * 137 + 447 = 92612 + 447 = 93059.
  EXPECT_EQ(model.Cell(Readings(), At(1500, 500, -90)), 93059);
  // S = 89 (r[160] = 450: one reading, no wall) at the odometry's origin: the
  // centre square, xb = yb = 6: 52 * 6 + 4 * 6 = 336; 676 * 89 + 336 = 60164 + 336 = 60500.
  EXPECT_EQ(model.Cell(Readings({{160, 450}}), At(0, 0, 0)), 60500);
  // S = 81 (wall parallel at 450 mm: the walls' heading is 0 modulo 90, the
  // odometry's -90, correction 0); x 7500, y 3500: xb = floor(14000 / 1000)
  // = 14, clamped 12, yb = 10, hb 3: 624 + 40 + 3 = 667; 676 * 81 + 667 = 54756 + 667 = 55423.
  EXPECT_EQ(model.Cell(LeftWall(450, 0), At(7500, 3500, -90)), 55423);
  // S = 57 (the same wall, turned 10 deg towards it: heading 10 modulo 90,
  // as the odometry says, correction 0) left of and below a RosAria-style
  // origin: xb = floor(6200 / 1000) = 6, yb = floor(6300 / 1000) = 6, hb 0:
  // 336; 676 * 57 + 336 = 38532 + 336 = 38868.
  EXPECT_EQ(model.Cell(LeftWall(450, 10), At(-300, -200, 10)), 38868);
  // The same scan, the odometry at (3000, 0, 0): the walls say 10 modulo 90,
  // so the correction is +10 and the pose (3000 cos 10, 3000 sin 10, 10) =
  // (2954.4, 520.9, 10): xb = 9, yb = floor(7020.9 / 1000) = 7 (the raw
  // odometry would give 6), hb 0: 468 + 28 = 496; 38532 + 496 = 39028.
  EXPECT_EQ(model.Cell(LeftWall(450, 10), At(3000, 0, 0)), 39028);
  // S = 87 (wall at 400 mm, turned 10 deg away: heading -10 modulo 90), the
  // odometry at (2000, 1000, 180): correction wrap(-10 - 180) = -10, pose
  // (2000 cos 10 + 1000 sin 10, -2000 sin 10 + 1000 cos 10, 170) =
  // (2143.3, 637.5, 170): xb 8, yb 7, hb lround(1.89) = 2: 416 + 28 + 2 = 446;
  // 676 * 87 + 446 = 58812 + 446 = 59258.
  EXPECT_EQ(model.Cell(LeftWall(400, -10), At(2000, 1000, 180)), 59258);
  // Without odometry, with a non-finite pose or without a scan cell: none.
  EXPECT_EQ(model.Cell(Readings()), std::nullopt);
  EXPECT_EQ(model.Cell(Readings(), StepContext{}), std::nullopt);
  EXPECT_EQ(model.Cell(Readings(), At(std::numeric_limits<double>::quiet_NaN(), 0, 0)), std::nullopt);
  Scan half = Readings();
  for (int i = 0; i <= 80; ++i) half.ranges_mm[i] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(model.Cell(half, At(0, 0, 0)), std::nullopt);  // 80 valid readings
}

TEST(ConfigSideFeatureModelTest, TheRunsWallFrameKeysTheCells) {
  const ConfigSideFeatureModel model;
  const CellTable table(model.CellCount());
  const std::unique_ptr<CellTrackerInterface> tracker = model.NewTracker(table);
  StepContext c = At(0, 0, 0);
  c.run_time_s = 0.0;
  // Switched on turned 10 deg towards a wall: correction +10, pose (0, 0, 10): 38868 (above).
  EXPECT_EQ(tracker->Update(LeftWall(450, 10), c), 38868);
  EXPECT_EQ(tracker->Describe(), "wall frame: odometry heading +10.0 deg");
  // (0, 0) is the middle of square 6 on both axes: 500 mm to the upper edges,
  // a tie that goes to x: 336 + 52, 336 + 4, then the corner 336 + 56 (707 mm).
  EXPECT_EQ(tracker->NearCells(), (std::vector<int>{38532 + 388, 38532 + 340, 38532 + 392}));
  // 1.5 s later (past settling) in open space (S = 137, no wall), the
  // odometry at (3000, 0, 0): the increment turned by the correction in
  // force, pose (2954.4, 520.9, 10): 496; 676 * 137 + 496 = 92612 + 496 = 93108.
  // A lone step there has no wall and keys the raw odometry: xb 9, yb 6, 492: 93104.
  c = At(3000, 0, 0);
  c.run_time_s = 1.5;
  EXPECT_EQ(tracker->Update(Readings(), c), 93108);
  EXPECT_EQ(model.Cell(Readings(), c), 93104);
  // Its near cells (NearPoseBins): x 2954.4 is 454.4 mm into square 9 (-1),
  // y 520.9 is 20.9 mm into square 7 (-1): y's 492 (20.9 mm), x's 444
  // (454.4 mm), the corner 440 (454.9 mm), each + 92612.
  EXPECT_EQ(tracker->NearCells(), (std::vector<int>{93104, 93056, 93052}));
  // Learning keys the same cells (its own frame over the taught steps).
  const std::unique_ptr<FeatureLearnerInterface> learner = model.NewFeatureLearner();
  ASSERT_NE(learner, nullptr);
  c = At(0, 0, 0);
  EXPECT_EQ(learner->Cell(LeftWall(450, 10), c), 38868);
  c = At(3000, 0, 0);
  c.run_time_s = 1.5;
  EXPECT_EQ(learner->Cell(Readings(), c), 93108);
  EXPECT_EQ(learner->Learned()->Name(), "config_side");
  // Beside the CPT it learns place's map: the first taught step, at the taught
  // frame's origin, is its one node and its one taught start.
  EXPECT_NE(learner->Learned()->LearnedText().find("nodes 1\n0 0 0\nstarts 1\n0 0 0\n"), std::string::npos);
  // A new run (the run time starts again) with no wall: no correction, the
  // centre bin 336: 92612 + 336 = 92948.
  c = At(0, 0, 0);
  EXPECT_EQ(tracker->Update(Readings(), c), 92948);
  EXPECT_EQ(tracker->Describe(), "wall frame: odometry heading +0.0 deg (no wall seen yet)");
}

TEST(ConfigSideFeatureModelTest, NearPoseBinsByHand) {
  using CS = ConfigSideFeatureModel;
  // (1200, -300, 0): x 7.7 squares from the grid's start, 300 mm below the
  // upper edge of square 7 (+1); y 6.2, 200 mm above the lower edge of square
  // 6 (-1). Own 52 * 7 + 4 * 6 = 388: y's 384 (200 mm), x's 440 (300 mm),
  // the corner 436 (sqrt(200^2 + 300^2) = 360.6 mm).
  EXPECT_EQ(CS::NearPoseBins({1200, -300, 0}), (std::vector<int>{384, 440, 436}));
  // (6200, 0, 90): square 12 is the last (its upper neighbour is off the
  // grid); y 6.5 is the middle, which counts as nearer the upper edge (+1):
  // own 52 * 12 + 4 * 6 + 1 = 649, only y's 653.
  EXPECT_EQ(CS::NearPoseBins({6200, 0, 90}), (std::vector<int>{653}));
  // (7000, 0, 0) is clamped into square 12 on x: no x neighbour, y's 648 + 4.
  EXPECT_EQ(CS::NearPoseBins({7000, 0, 0}), (std::vector<int>{652}));
  // The heading bin stays: (-2400, 1700, 180): x 4.1 (-1, 100 mm), y 8.2
  // (-1, 200 mm), hb 2; own 208 + 32 + 2 = 242: x's 190, y's 238, corner 186.
  EXPECT_EQ(CS::NearPoseBins({-2400, 1700, 180}), (std::vector<int>{190, 238, 186}));
  EXPECT_TRUE(CS::NearPoseBins({std::nan(""), 0, 0}).empty());
}

TEST(ConfigSideFeatureModelTest, DescribeCell) {
  const ConfigSideFeatureModel model;
  EXPECT_EQ(model.DescribeCell(55423),
            "LD=4 (400-499 mm) LO=parallel FD=mid RD=far | wall frame x 5500.. mm, y 3500..4499 mm, heading -y");
  EXPECT_EQ(model.DescribeCell(676 * 81 + 1),  // xb 0, yb 0, hb 1
            "LD=4 (400-499 mm) LO=parallel FD=mid RD=far | wall frame x ..-5501 mm, y ..-5501 mm, heading +y");
  EXPECT_EQ(model.Coarse()->DescribeCell(4 * 81 + 1), "LD=4 (400-499 mm) LO=parallel FD=mid RD=far | wall frame heading +y");
  EXPECT_NE(model.DescribeCell(97344).find("invalid"), std::string::npos);
  EXPECT_NE(model.DescribeCell(-1).find("invalid"), std::string::npos);
  EXPECT_NE(model.Coarse()->DescribeCell(576).find("invalid"), std::string::npos);
}

// ---------------------------------------------------------------- place_side

TEST(PlaceSideFeatureModelTest, NameCountCoarseCells) {
  const PlaceSideFeatureModel model;
  EXPECT_EQ(model.Name(), "place_side");
  EXPECT_EQ(model.CellCount(), 92304);  // 144 * 641
  EXPECT_TRUE(model.NeedsOdometry());
  ASSERT_NE(model.Coarse(), nullptr);
  EXPECT_EQ(model.Coarse()->Name(), "side_weighted");
  // place cell 640 P + 5 node + h = 640 * 75 + 5 * 7 + 2 = 48037: bin 37;
  // with S = 81: 641 * 81 + 37 = 51921 + 37 = 51958.
  EXPECT_EQ(PlaceSideFeatureModel::CellOf(81, 48037), 51958);
  EXPECT_EQ(model.CoarseCell(51958), 81);
  // The last place bin (node 127, h 4 = 639) and the gate's bin 640 of S = 143.
  EXPECT_EQ(PlaceSideFeatureModel::CellOf(143, 640 * 179 + 639), 641 * 143 + 639);
  EXPECT_EQ(model.CoarseCell(92303), 143);  // 641 * 143 + 640
  EXPECT_EQ(model.DescribeCell(51958), "LD=4 (400-499 mm) LO=parallel FD=mid RD=far | place node 7, heading bin 2");
  // S = 143 = 18 * 7 + 6 * 2 + 2 * 2 + 1: LD 7, LO 2 (opening), FD 2, RD 1.
  EXPECT_EQ(model.DescribeCell(92303), "LD=7 (700+ mm) LO=opening FD=far RD=far | not localised");
  EXPECT_NE(model.DescribeCell(92304).find("invalid"), std::string::npos);
  // The parameters are place's and the gate's.
  const auto params = model.Parameters();
  ASSERT_GE(params.size(), 2u);
  EXPECT_EQ(params[params.size() - 2].name, "gate_spread_mm");
  EXPECT_EQ(params[params.size() - 2].value, 300.0);
  EXPECT_EQ(params.back().name, "gate_spread_deg");
  EXPECT_EQ(params.back().value, 20.0);
}

TEST(PlaceSideFeatureModelTest, GateEdges) {
  PlaceEstimate e;
  e.spread_mm = 300.0;
  e.spread_deg = 20.0;
  EXPECT_TRUE(PlaceSideFeatureModel::Localised(e));  // the bounds are localised
  e.spread_mm = 300.1;
  EXPECT_FALSE(PlaceSideFeatureModel::Localised(e));
  e.spread_mm = 10.0;
  e.spread_deg = 20.1;
  EXPECT_FALSE(PlaceSideFeatureModel::Localised(e));
}

TEST(PlaceSideFeatureModelTest, LearningUsesPlacesPassWithTheSideCell) {
  // The same taught steps through place's own learning pass and through
  // place_side's: every cell is 641 S + (place's cell mod 640).
  const PlaceFeatureModel place;
  const PlaceSideFeatureModel model;
  auto place_pass = place.NewFeatureLearner();
  auto side_pass = model.NewFeatureLearner();
  ASSERT_NE(side_pass, nullptr);
  const SideWeightedFeatureModel side;
  int cells = 0;
  for (int k = 0; k < 40; ++k) {
    const Scan scan = LeftWall(400.0 + 5.0 * (k % 10), (k % 7) - 3.0);
    StepContext context = At(30.0 * k, 0.0, 0.0);
    context.run_time_s = 0.1 * k;
    const std::optional<int> p = place_pass->Cell(scan, context);
    const std::optional<int> s = side_pass->Cell(scan, context);
    ASSERT_EQ(p.has_value(), s.has_value()) << k;
    if (!p) continue;
    ++cells;
    EXPECT_EQ(*s, 641 * *side.Cell(scan) + *p % 640) << k;
  }
  EXPECT_GT(cells, 0);
  // What was learned is place's map, and it rides in the model's text.
  const auto learned = side_pass->Learned();
  EXPECT_EQ(learned->Name(), "place_side");
  EXPECT_EQ(learned->LearnedText(), place_pass->Learned()->LearnedText());
  const auto back = model.WithLearnedText(learned->LearnedText());
  EXPECT_EQ(back->Name(), "place_side");
  EXPECT_EQ(back->LearnedText(), learned->LearnedText());
}

TEST(PlaceSideFeatureModelTest, AnUnlocalisedRobotUsesTheGateBin) {
  // With nothing learned place has no map, so no belief: every step goes
  // to the gate's bin 640 of its side cell, which no taught step has.
  const PlaceSideFeatureModel model;
  const CellTable table(model.CellCount());
  auto tracker = model.NewTracker(table, 7);
  StepContext context = At(0, 0, 0);
  EXPECT_EQ(tracker->Update(LeftWall(450, 0), context), 641 * 81 + 640);
  context.odometry = Pose2D{100, 0, 0};
  EXPECT_EQ(tracker->Update(Readings({{160, 450}}), context), 641 * 89 + 640);
  Scan half = Readings();
  for (int i = 0; i <= 80; ++i) half.ranges_mm[i] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(tracker->Update(half, context), std::nullopt);
}

}  // namespace
}  // namespace bayes_imitation
