// The worked examples of docs/side_weighted_model.md and its edge cases.
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/features/side_weighted_feature_model.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "left_wall_scans.h"

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {
namespace {

struct WorkedExample {
  std::string name;
  Scan scan;
  double left, left_front, left_rear, front, right;
  int ld, lo, fd, rd, cell;
};

TEST(SideWeightedFeatureModelTest, WorkedExamples) {
  const WorkedExample examples[] = {
      {"none", Readings(), 2621.0, 2621.0, 3494.1, 3995.0, 2621.0, 7, 1, 2, 1, 137},
      {"r[160]=450", Readings({{160, 450}}), 443.2, 2621.0, 443.2, 3995.0, 2621.0, 4, 2, 2, 1, 89},
      {"r[130]=500", Readings({{130, 500}}), 383.0, 383.0, 3494.1, 3995.0, 2621.0, 3, 0, 2, 1, 59},
      {"r[80]=400", Readings({{80, 400}}), 2621.0, 2621.0, 3494.1, 400.0, 2621.0, 7, 1, 0, 1, 133},
      {"r[120]=300", Readings({{120, 300}}), 2621.0, 2621.0, 3494.1, 300.0, 2621.0, 7, 1, 0, 1, 133},
      {"r[121]=300", Readings({{121, 300}}), 196.8, 196.8, 3494.1, 3995.0, 2621.0, 1, 0, 2, 1, 23},
      {"r[0]=300", Readings({{0, 300}}), 2621.0, 2621.0, 3494.1, 3995.0, 295.4, 7, 1, 2, 0, 136},
      {"r[140]=r[141]=600", Readings({{140, 600}, {141, 600}}), 519.6, 519.6, 524.8, 3995.0, 2621.0, 5, 1, 2, 1,
       101},
      {"r[121]=10 invalid", Readings({{121, 10}}), 2673.2, 2673.2, 3494.1, 3995.0, 2621.0, 7, 1, 2, 1, 137},
      {"parallel wall 450", LeftWall(450, 0), 450.0, 450.0, 450.0, 700.1, 2621.0, 4, 1, 1, 1, 81},
      {"wall 450 turned 10 towards", LeftWall(450, 10), 379.9, 379.9, 416.3, 587.4, 2621.0, 3, 0, 1, 1, 57},
      {"wall 400 turned 10 away", LeftWall(400, -10), 419.2, 452.2, 419.2, 800.0, 2621.0, 4, 2, 1, 1, 87},
  };
  const SideWeightedFeatureModel model;
  for (const WorkedExample& e : examples) {
    SCOPED_TRACE(e.name);
    const auto f = model.Compute(e.scan);
    ASSERT_TRUE(f.has_value());
    EXPECT_NEAR(f->left_mm, e.left, 0.05);
    EXPECT_NEAR(f->left_front_mm, e.left_front, 0.05);
    EXPECT_NEAR(f->left_rear_mm, e.left_rear, 0.05);
    EXPECT_NEAR(f->front_mm, e.front, 0.05);
    EXPECT_NEAR(f->right_mm, e.right, 0.05);
    EXPECT_EQ(f->left_distance, e.ld);
    EXPECT_EQ(f->left_orientation, e.lo);
    EXPECT_EQ(f->front_distance, e.fd);
    EXPECT_EQ(f->right_distance, e.rd);
    EXPECT_EQ(f->cell, e.cell);
    EXPECT_EQ(model.Cell(e.scan), e.cell);
  }
}

TEST(SideWeightedFeatureModelTest, FewerThanHalfValidHasNoCell) {
  const SideWeightedFeatureModel model;
  Scan scan = Readings();
  for (int i = 0; i <= 80; ++i) scan.ranges_mm[i] = 0.0;  // 81 invalid, 80 valid
  EXPECT_FALSE(model.Cell(scan).has_value());
  scan.ranges_mm[80] = 3995.0;  // 81 valid: 2 * 81 >= 161
  EXPECT_EQ(model.Cell(scan), 137);
  // NaN and -inf are invalid, +inf counts as 3995.
  scan = Readings({{130, std::numeric_limits<double>::quiet_NaN()},
                   {131, -std::numeric_limits<double>::infinity()},
                   {150, std::numeric_limits<double>::infinity()}});
  EXPECT_EQ(model.Cell(scan), 137);
}

// Boundaries by hand: LD bins at multiples of 100 mm of lateral distance
// (beam 160's |sin 80| = 0.98481), Δ = ±20 is parallel, F = 450 / 900 and
// R = 450 fall in the farther class.
TEST(SideWeightedFeatureModelTest, Boundaries) {
  const SideWeightedFeatureModel model;
  const double s80 = std::sin(80.0 * M_PI / 180.0);
  EXPECT_EQ(model.Compute(Readings({{160, 500.0 / s80 + 1e-6}}))->left_distance, 5);
  EXPECT_EQ(model.Compute(Readings({{160, 500.0 / s80 - 1e-6}}))->left_distance, 4);
  EXPECT_EQ(model.Compute(Readings({{160, 99.0}}))->left_distance, 0);
  // Δ: beam 150 (70 deg) and beam 130 (50 deg) at lateral 500 and 480 / 520.
  const auto at = [](int beam, double lateral) {
    return lateral / std::sin(BeamAngleDeg(beam) * M_PI / 180.0);
  };
  EXPECT_EQ(model.Compute(Readings({{150, at(150, 500)}, {130, at(130, 479.9)}}))->left_orientation, 0);
  EXPECT_EQ(model.Compute(Readings({{150, at(150, 500)}, {130, at(130, 480.1)}}))->left_orientation, 1);
  EXPECT_EQ(model.Compute(Readings({{150, at(150, 500)}, {130, at(130, 519.9)}}))->left_orientation, 1);
  EXPECT_EQ(model.Compute(Readings({{150, at(150, 500)}, {130, at(130, 520.1)}}))->left_orientation, 2);
  EXPECT_EQ(model.Compute(Readings({{80, 449.9}}))->front_distance, 0);
  EXPECT_EQ(model.Compute(Readings({{80, 450.0}}))->front_distance, 1);
  EXPECT_EQ(model.Compute(Readings({{80, 899.9}}))->front_distance, 1);
  EXPECT_EQ(model.Compute(Readings({{80, 900.0}}))->front_distance, 2);
  EXPECT_EQ(model.Compute(Readings({{0, 449.9 / s80}}))->right_distance, 0);
  EXPECT_EQ(model.Compute(Readings({{0, 450.1 / s80}}))->right_distance, 1);
}

TEST(SideWeightedFeatureModelTest, CellsCoverTheRangeAndDescribeThemselves) {
  const SideWeightedFeatureModel model;
  EXPECT_EQ(model.CellCount(), 144);
  EXPECT_EQ(model.Name(), "side_weighted");
  std::set<std::string> descriptions;
  for (int cell = 0; cell < model.CellCount(); ++cell) descriptions.insert(model.DescribeCell(cell));
  EXPECT_EQ(descriptions.size(), 144u);
  EXPECT_EQ(model.DescribeCell(81), "LD=4 (400-499 mm) LO=parallel FD=mid RD=far");
  EXPECT_EQ(model.DescribeCell(137), "LD=7 (700+ mm) LO=parallel FD=far RD=far");
  EXPECT_EQ(model.DescribeCell(0), "LD=0 (0-99 mm) LO=closing FD=near RD=near");
  EXPECT_EQ(model.DescribeCell(144), "invalid cell 144");
  EXPECT_EQ(SideWeightedFeatureModel::CellOf(7, 2, 2, 1), 143);
}

TEST(SideWeightedFeatureModelTest, TheFactoryKnowsItByName) {
  const auto model = CreateFeatureModel("side_weighted");
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->Name(), "side_weighted");
  EXPECT_EQ(model->CellCount(), 144);
  EXPECT_EQ(model->Cell(LeftWall(450, 0)), 81);
}

}  // namespace
}  // namespace bayes_imitation
