// config_place's binning against hand computation (docs/models.md,
// "config_place"): the pose bin of a place in the taught frame (negative
// coordinates included), the confidence gate, the cell and its description.
// Its learning pass and filter on a ray-cast world: localisation_test.cpp.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/config_place_feature_model.h"

namespace bayes_imitation {
namespace {

using M = ConfigPlaceFeatureModel;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(ConfigPlaceFeatureModelTest, PoseBinByHand) {
  // (-1500, 2300, -90): xb = floor(4500 / 1000) = 4, yb = floor(8300 / 1000) = 8,
  // hb = lround(-1) mod 4 = 3: 48 * 4 + 4 * 8 + 3 = 227.
  EXPECT_EQ(M::PoseBin({-1500.0, 2300.0, -90.0}), 227);
  // The first taught start, facing its own heading: xb = yb = 6, hb = 0: 288 + 24 = 312.
  EXPECT_EQ(M::PoseBin({0.0, 0.0, 0.0}), 312);
  // Just below zero is the bin below: -1 mm -> xb 5.
  EXPECT_EQ(M::PoseBin({-1.0, 0.0, 0.0}), 48 * 5 + 4 * 6);
  // Clamped: x -7000 -> -1 -> 0; y 9000 -> 15 -> 11; 45 deg -> lround(0.5) = 1: 44 + 1 = 45.
  EXPECT_EQ(M::PoseBin({-7000.0, 9000.0, 45.0}), 45);
  // The first bin begins at -6000 exactly; 5999.9 is still bin 11; 180 deg -> 2: 44 + 2 = 46.
  EXPECT_EQ(M::PoseBin({-6000.0, 5999.9, 180.0}), 46);
  // Headings: halves away from zero, any turn: -45 -> -1 -> 3; 135 -> 2; -135 -> -2 -> 2; 400 -> 40 -> 0.
  EXPECT_EQ(*M::PoseBin({0.0, 0.0, -45.0}) % 4, 3);
  EXPECT_EQ(*M::PoseBin({0.0, 0.0, 135.0}) % 4, 2);
  EXPECT_EQ(*M::PoseBin({0.0, 0.0, -135.0}) % 4, 2);
  EXPECT_EQ(*M::PoseBin({0.0, 0.0, 400.0}) % 4, 0);
  EXPECT_EQ(M::PoseBin({1e300, -1e300, 1e300}).has_value(), true);  // huge values clamp, no overflow
  EXPECT_FALSE(M::PoseBin({kNaN, 0.0, 0.0}));
  EXPECT_FALSE(M::PoseBin({0.0, 0.0, std::numeric_limits<double>::infinity()}));
}

TEST(ConfigPlaceFeatureModelTest, ConfidenceGate) {
  EXPECT_TRUE(M::Confident(150.0, 10.0, 0.5));  // the bounds themselves pass
  EXPECT_FALSE(M::Confident(150.1, 10.0, 0.5));
  EXPECT_FALSE(M::Confident(150.0, 10.1, 0.5));
  EXPECT_FALSE(M::Confident(150.0, 10.0, 0.49));
  EXPECT_FALSE(M::Confident(kNaN, 0.0, 1.0));
}

TEST(ConfigPlaceFeatureModelTest, CellsAndTheirDescription) {
  const M model;
  // 180 paper cells x (12 x 12 x 4 + 1) = 180 x 577 = 103860.
  EXPECT_EQ(model.CellCount(), 103860);
  // Paper cell 7 at pose 227: 577 * 7 + 227 = 4266; its coarse cell is 7.
  EXPECT_EQ(model.CoarseCell(4266), 7);
  EXPECT_EQ(model.CoarseCell(577 * 7 + 576), 7);
  const std::string paper7 = model.Coarse()->DescribeCell(7);
  EXPECT_EQ(model.DescribeCell(4266), paper7 + " | taught x -2000..-1001 mm, y 2000..2999 mm, heading -y");
  EXPECT_EQ(model.DescribeCell(577 * 7 + 576), paper7 + " | place not known");
  EXPECT_EQ(model.DescribeCell(577 * 7 + 45), paper7 + " | taught x ..-5001 mm, y 5000.. mm, heading +y");
  EXPECT_EQ(model.DescribeCell(-1), "invalid cell -1");
  EXPECT_EQ(model.DescribeCell(103860), "invalid cell 103860");
  EXPECT_TRUE(model.NeedsOdometry());
  EXPECT_TRUE(model.LearnedText().empty());  // nothing learned: no map
}

}  // namespace
}  // namespace bayes_imitation
