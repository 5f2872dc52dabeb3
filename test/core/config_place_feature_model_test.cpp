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
  // (-1500, 2300, -90): xb = floor(5000 / 1000) = 5 (the first value of bin 5),
  // yb = floor(8800 / 1000) = 8, hb = lround(-1) mod 4 = 3: 52 * 5 + 4 * 8 + 3 = 295.
  EXPECT_EQ(M::PoseBin({-1500.0, 2300.0, -90.0}), 295);
  // The first taught start, facing its own heading: xb = yb = 6, hb = 0: 312 + 24 = 336;
  // its square runs from -500 to 499.
  EXPECT_EQ(M::PoseBin({0.0, 0.0, 0.0}), 336);
  EXPECT_EQ(M::PoseBin({-500.0, 499.9, 0.0}), 336);
  EXPECT_EQ(M::PoseBin({-500.1, 0.0, 0.0}), 52 * 5 + 4 * 6);
  // Clamped: x -7000 -> floor(-0.5) = -1 -> 0; y 9000 -> 15 -> 12; 45 deg -> lround(0.5) = 1: 48 + 1 = 49.
  EXPECT_EQ(M::PoseBin({-7000.0, 9000.0, 45.0}), 49);
  // The first bin begins at -6500 exactly; 6499.9 is still bin 12; 180 deg -> 2: 48 + 2 = 50.
  EXPECT_EQ(M::PoseBin({-6500.0, 6499.9, 180.0}), 50);
  // Headings: halves away from zero, any turn: -45 -> -1 -> 3; 135 -> 2; -135 -> -2 -> 2; 400 -> 40 -> 0.
  EXPECT_EQ(*M::PoseBin({0.0, 0.0, -45.0}) % 4, 3);
  EXPECT_EQ(*M::PoseBin({0.0, 0.0, 135.0}) % 4, 2);
  EXPECT_EQ(*M::PoseBin({0.0, 0.0, -135.0}) % 4, 2);
  EXPECT_EQ(*M::PoseBin({0.0, 0.0, 400.0}) % 4, 0);
  // Huge values clamp, no overflow: x -> 12, y -> 0, heading fmod(1e300, 360) whatever it is.
  EXPECT_EQ(*M::PoseBin({1e300, -1e300, 1e300}) / 4, 52 * 12 / 4);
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
  // 180 paper cells x (13 x 13 x 4 + 1) = 180 x 677 = 121860.
  EXPECT_EQ(model.CellCount(), 121860);
  // Paper cell 7 at pose 295: 677 * 7 + 295 = 5034; its coarse cell is 7.
  EXPECT_EQ(model.CoarseCell(5034), 7);
  EXPECT_EQ(model.CoarseCell(677 * 7 + 676), 7);
  const std::string paper7 = model.Coarse()->DescribeCell(7);
  EXPECT_EQ(model.DescribeCell(5034), paper7 + " | taught x -1500..-501 mm, y 1500..2499 mm, heading -y");
  EXPECT_EQ(model.DescribeCell(677 * 7 + 676), paper7 + " | place not known");
  EXPECT_EQ(model.DescribeCell(677 * 7 + 49), paper7 + " | taught x ..-5501 mm, y 5500.. mm, heading +y");
  EXPECT_EQ(model.DescribeCell(-1), "invalid cell -1");
  EXPECT_EQ(model.DescribeCell(121860), "invalid cell 121860");
  EXPECT_TRUE(model.NeedsOdometry());
  EXPECT_TRUE(model.LearnedText().empty());  // nothing learned: no map
}

}  // namespace
}  // namespace bayes_imitation
