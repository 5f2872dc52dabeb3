// The wall-following refinements of docs/models.md ("config_side",
// "place_side") against hand computation: side_weighted's cell (its worked
// examples in docs/side_weighted_model.md) times a pose or place bin.
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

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
  EXPECT_EQ(model.CellCount(), 18432);  // 144 * 128
  EXPECT_TRUE(model.NeedsOdometry());
  ASSERT_NE(model.Coarse(), nullptr);
  EXPECT_EQ(model.Coarse()->Name(), "side_weighted");
  EXPECT_EQ(model.CoarseCell(10495), 81);  // 10495 = 128 * 81 + 127
  EXPECT_EQ(model.CoarseCell(127), 0);
  EXPECT_EQ(model.CoarseCell(128), 1);
  EXPECT_EQ(model.CoarseCell(18431), 143);
  EXPECT_EQ(CreateFeatureModel("config_side")->Name(), "config_side");
}

TEST(ConfigSideFeatureModelTest, HandComputedCells) {
  const ConfigSideFeatureModel model;
  // S = 137 (no readings); pose x 1500, y 500, -90 deg: 16 * 1 + 4 * 0 + 3 = 19;
  // 128 * 137 + 19 = 17536 + 19 = 17555.
  EXPECT_EQ(model.Cell(Readings(), At(1500, 500, -90)), 17555);
  // S = 89 (r[160] = 450) at the odometry's origin: pose 0; 128 * 89 = 11392.
  EXPECT_EQ(model.Cell(Readings({{160, 450}}), At(0, 0, 0)), 11392);
  // S = 81 (wall parallel at 450 mm); x 7500, y 3500, -90 deg:
  // 16 * 7 + 4 * 3 + 3 = 127; 128 * 81 + 127 = 10368 + 127 = 10495.
  EXPECT_EQ(model.Cell(LeftWall(450, 0), At(7500, 3500, -90)), 10495);
  // S = 57 (the same wall, turned 10 deg towards it) left of and below a
  // RosAria-style origin: both clamp to bin 0, heading 10 deg is east: 128 * 57 = 7296.
  EXPECT_EQ(model.Cell(LeftWall(450, 10), At(-300, -200, 10)), 7296);
  // S = 87 (wall at 400 mm, turned 10 deg away), x 2000, y 1000, 180 deg:
  // 16 * 2 + 4 * 1 + 2 = 38; 128 * 87 + 38 = 11136 + 38 = 11174.
  EXPECT_EQ(model.Cell(LeftWall(400, -10), At(2000, 1000, 180)), 11174);
  // Without odometry, with a non-finite pose, or without a scan cell: none.
  EXPECT_EQ(model.Cell(Readings()), std::nullopt);
  EXPECT_EQ(model.Cell(Readings(), StepContext{}), std::nullopt);
  EXPECT_EQ(model.Cell(Readings(), At(std::numeric_limits<double>::quiet_NaN(), 0, 0)), std::nullopt);
  Scan half = Readings();
  for (int i = 0; i <= 80; ++i) half.ranges_mm[i] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(model.Cell(half, At(0, 0, 0)), std::nullopt);  // 80 valid readings
}

TEST(ConfigSideFeatureModelTest, DescribeCell) {
  const ConfigSideFeatureModel model;
  EXPECT_EQ(model.DescribeCell(10495),
            "LD=4 (400-499 mm) LO=parallel FD=mid RD=far | pose x 7000+ mm, y 3000+ mm, heading south");
  EXPECT_NE(model.DescribeCell(18432).find("invalid"), std::string::npos);
  EXPECT_NE(model.DescribeCell(-1).find("invalid"), std::string::npos);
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
