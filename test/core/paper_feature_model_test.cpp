// The worked examples and every edge case of the paper model (docs/models.md, "paper").
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/features/paper_feature_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/reading.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;

struct WorkedExample {
  const char* name;
  Scan scan;
  int distance, a, b, angle, cell;
};

// The table "Worked examples" of the spec, row by row.
TEST(PaperFeatureModelTest, SpecWorkedExamples) {
  const WorkedExample examples[] = {
      {"none", FarScan(), 6, 0, 1, 0, 150},
      {"r[80]=250", FarScan({{80, 250}}), 3, 3, 0, 15, 75},
      {"r[0]=700 r[160]=450", FarScan({{0, 700}, {160, 450}}), 5, 5, 0, 25, 145},
      {"r[26]=300 r[27]=310", FarScan({{26, 300}, {27, 310}}), 3, 0, 1, 0, 60},
      {"r[79]=120 r[80]=580", FarScan({{79, 120}, {80, 580}}), 1, 2, 3, 12, 12},
      {"r[100]=30", FarScan({{100, 30}}), 1, 3, 0, 15, 15},
      {"r[50]=10 invalid", FarScan({{50, 10}}), 6, 0, 1, 0, 150},
  };
  const PaperFeatureModel model;
  for (const WorkedExample& e : examples) {
    SCOPED_TRACE(e.name);
    const auto f = model.Compute(e.scan);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->distance, e.distance);
    EXPECT_EQ(f->first_cone, e.a);
    EXPECT_EQ(f->second_cone, e.b);
    EXPECT_EQ(f->angle, e.angle);
    EXPECT_EQ(f->cell, e.cell);
    ASSERT_TRUE(model.Cell(e.scan).has_value());
    EXPECT_EQ(*model.Cell(e.scan), e.cell);
  }
}

TEST(PaperFeatureModelTest, NameAndCellCount) {
  const PaperFeatureModel model;
  EXPECT_EQ(model.Name(), "paper");
  EXPECT_EQ(model.CellCount(), 180);
  const auto created = CreateFeatureModel("paper");
  ASSERT_NE(created, nullptr);
  EXPECT_EQ(created->CellCount(), 180);
  EXPECT_THROW(CreateFeatureModel("nope"), UnknownFeatureModelError);
}

// Cones of 27, 27, 26, 27, 27, 27 beams: first and last beams by hand from
// cone(i) = min(5, floor(6 i / 160)).
TEST(PaperFeatureModelTest, ConeBoundaries) {
  const int first[6] = {0, 27, 54, 80, 107, 134};
  const int last[6] = {26, 53, 79, 106, 133, 160};
  const int sizes[6] = {27, 27, 26, 27, 27, 27};
  int count[6] = {};
  for (int i = 0; i < kScanBeams; ++i) ++count[PaperFeatureModel::ConeOfBeam(i)];
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(count[k], sizes[k]) << "cone " << k;
    EXPECT_EQ(PaperFeatureModel::ConeOfBeam(first[k]), k);
    EXPECT_EQ(PaperFeatureModel::ConeOfBeam(last[k]), k);
    if (k > 0) {
      EXPECT_EQ(PaperFeatureModel::ConeOfBeam(first[k] - 1), k - 1);
    }
  }
}

// One near reading on each boundary beam of every cone lands in that cone.
TEST(PaperFeatureModelTest, BoundaryBeamsOfEveryCone) {
  const int first[6] = {0, 27, 54, 80, 107, 134};
  const int last[6] = {26, 53, 79, 106, 133, 160};
  const PaperFeatureModel model;
  for (int k = 0; k < 6; ++k) {
    for (int beam : {first[k], last[k]}) {
      SCOPED_TRACE("beam " + std::to_string(beam));
      const auto f = model.Compute(FarScan({{beam, 300}}));
      ASSERT_TRUE(f.has_value());
      EXPECT_EQ(f->first_cone, k);
      EXPECT_EQ(f->second_cone, k == 0 ? 1 : 0);  // the rest tie at 3995: lowest index
      EXPECT_EQ(f->distance, 3);
      EXPECT_DOUBLE_EQ(f->cone_min_mm[k], 300.0);
    }
  }
}

// D = lround(min(m, 600) / 100), halves up, 0 merged into 1.
TEST(PaperFeatureModelTest, DistanceRoundsHalvesUp) {
  EXPECT_EQ(PaperFeatureModel::DistanceOf(250), 3);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(450), 5);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(649), 6);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(549), 5);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(550), 6);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(149.999), 1);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(150), 2);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(350), 4);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(50), 1);   // lround(0.5) = 1
  EXPECT_EQ(PaperFeatureModel::DistanceOf(49), 1);   // D = 0 merged into 1
  EXPECT_EQ(PaperFeatureModel::DistanceOf(20), 1);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(600), 6);
  EXPECT_EQ(PaperFeatureModel::DistanceOf(3995), 6);  // clipped at 600
  const PaperFeatureModel model;
  EXPECT_EQ(model.Compute(FarScan({{80, 450}}))->distance, 5);
  EXPECT_EQ(model.Compute(FarScan({{80, 250}}))->distance, 3);
  EXPECT_EQ(model.Compute(FarScan({{80, 649}}))->distance, 6);
  EXPECT_EQ(model.Compute(FarScan({{80, 549}}))->distance, 5);
}

TEST(PaperFeatureModelTest, TiesGoToLowerCone) {
  const PaperFeatureModel model;
  // Nearest tie between cones 0 and 5: a = 0, b = 5, A = 5 * 0 + (5 - 1) = 4.
  auto f = model.Compute(FarScan({{10, 300}, {150, 300}}));
  EXPECT_EQ(f->first_cone, 0);
  EXPECT_EQ(f->second_cone, 5);
  EXPECT_EQ(f->angle, 4);
  // Nearest tie between cones 4 and 2: a = 2, b = 4, A = 10 + 3 = 13.
  f = model.Compute(FarScan({{120, 200}, {60, 200}}));
  EXPECT_EQ(f->first_cone, 2);
  EXPECT_EQ(f->second_cone, 4);
  EXPECT_EQ(f->angle, 13);
  EXPECT_EQ(f->cell, 30 * 1 + 13);
  // Second-place tie between cones 1 and 5 behind cone 3: b = 1, A = 15 + 1.
  f = model.Compute(FarScan({{90, 300}, {40, 400}, {150, 400}}));
  EXPECT_EQ(f->first_cone, 3);
  EXPECT_EQ(f->second_cone, 1);
  EXPECT_EQ(f->angle, 16);
}

TEST(PaperFeatureModelTest, ReadingValidityRules) {
  const PaperFeatureModel model;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Invalid readings are ignored: the cell is the all-far cell 150.
  for (double bad : {nan, -inf, 19.999, 0.0, -5.0, 10.0}) {
    SCOPED_TRACE(bad);
    EXPECT_EQ(*model.Cell(FarScan({{80, bad}})), 150);
  }
  // 20 mm is valid (D = 0 merged into 1, cone 3).
  EXPECT_EQ(*model.Cell(FarScan({{80, 20.0}})), 15);
  // Above 3995 and +inf count as 3995: cone 3 does not become nearest.
  auto f = model.Compute(FarScan({{80, 5000.0}, {81, inf}}));
  EXPECT_DOUBLE_EQ(f->cone_min_mm[3], 3995.0);
  EXPECT_EQ(f->cell, 150);
  // A cone with no valid reading has m = 3995.
  Scan scan = FarScan({{120, 500}});
  for (int i = 0; i <= 26; ++i) scan.ranges_mm[static_cast<size_t>(i)] = nan;
  f = model.Compute(scan);
  ASSERT_TRUE(f.has_value());
  EXPECT_DOUBLE_EQ(f->cone_min_mm[0], 3995.0);
  EXPECT_EQ(f->first_cone, 4);
  EXPECT_EQ(f->second_cone, 0);
}

// "Fewer than half of its readings valid": 80 of 161 has no cell, 81 has one.
TEST(PaperFeatureModelTest, HalfValidRule) {
  const PaperFeatureModel model;
  Scan scan = FarScan();
  for (int i = 0; i < 81; ++i) scan.ranges_mm[static_cast<size_t>(i)] = 5.0;  // 80 valid left
  EXPECT_FALSE(model.Cell(scan).has_value());
  EXPECT_FALSE(model.Compute(scan).has_value());
  scan.ranges_mm[0] = 3995.0;  // 81 valid
  EXPECT_TRUE(model.Cell(scan).has_value());
  Scan none;
  none.ranges_mm.fill(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(model.Cell(none).has_value());
}

// The spec read literally, written independently of the (vectorised) model:
// returns {D, a, b, cell} or D = -1 for no cell.
std::vector<int> ReferenceFeatures(const Scan& scan) {
  double m[6] = {3995, 3995, 3995, 3995, 3995, 3995};
  int valid = 0;
  for (int i = 0; i < 161; ++i) {
    const std::optional<double> r = ValidReadingMm(scan.ranges_mm[static_cast<size_t>(i)]);
    if (!r) continue;
    ++valid;
    const int cone = std::min(5, static_cast<int>(std::floor(6.0 * i / 160.0)));
    m[cone] = std::min(m[cone], *r);
  }
  if (valid * 2 < 161) return {-1, -1, -1, -1};
  std::vector<std::pair<double, int>> order;
  for (int k = 0; k < 6; ++k) order.push_back({m[k], k});
  std::sort(order.begin(), order.end());
  const int a = order[0].second, b = order[1].second;
  const double nearest = std::min(order[0].first, 600.0);
  const int d = std::max(1, static_cast<int>(std::floor(nearest / 100.0 + 0.5)));
  const int angle = 5 * a + (b < a ? b : b - 1);
  return {d, a, b, 30 * (d - 1) + angle};
}

// 200000 random scans mixing walls, ties, exact boundaries (20, 3995, x50)
// and every kind of invalid reading agree with the literal reading.
TEST(PaperFeatureModelTest, AgreesWithLiteralSpecOnRandomScans) {
  std::mt19937_64 rng(11);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double specials[] = {nan, inf, -inf, 0.0, -1.0, 19.999, 20.0, 49.999, 50.0, 149.999, 150.0,
                             250.0, 450.0, 549.0, 550.0, 600.0, 649.0, 3995.0, 3995.5, 5000.0};
  std::uniform_real_distribution<double> range(0.0, 4500.0);
  const PaperFeatureModel model;
  int with_cell = 0;
  for (int n = 0; n < 200000; ++n) {
    Scan scan;
    const int invalid_percent = static_cast<int>(rng() % 80);
    const double wall = std::round(range(rng));
    for (int i = 0; i < 161; ++i) {
      const int roll = static_cast<int>(rng() % 100);
      double r = roll < 40 ? wall : std::round(range(rng));
      if (roll % 7 == 0) r = specials[rng() % (sizeof(specials) / sizeof(specials[0]))];
      if (static_cast<int>(rng() % 100) < invalid_percent) r = (rng() % 2) ? nan : 5.0;
      scan.ranges_mm[static_cast<size_t>(i)] = r;
    }
    const std::vector<int> expected = ReferenceFeatures(scan);
    const auto f = model.Compute(scan);
    if (expected[0] < 0) {
      ASSERT_FALSE(f.has_value()) << "scan " << n;
      continue;
    }
    ++with_cell;
    ASSERT_TRUE(f.has_value()) << "scan " << n;
    ASSERT_EQ(std::vector<int>({f->distance, f->first_cone, f->second_cone, f->cell}), expected)
        << "scan " << n;
  }
  EXPECT_GT(with_cell, 50000);
  EXPECT_LT(with_cell, 190000);
}

TEST(PaperFeatureModelTest, AngleIsABijectionOfOrderedConePairs) {
  std::set<int> angles;
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 6; ++b) {
      if (a == b) continue;
      const int angle = PaperFeatureModel::AngleOf(a, b);
      EXPECT_GE(angle, 0);
      EXPECT_LT(angle, 30);
      angles.insert(angle);
      int a2 = -1, b2 = -1;
      PaperFeatureModel::ConesOfAngle(angle, &a2, &b2);
      EXPECT_EQ(a2, a);
      EXPECT_EQ(b2, b);
    }
  }
  EXPECT_EQ(angles.size(), 30u);
}

TEST(PaperFeatureModelTest, DescribeCell) {
  const PaperFeatureModel model;
  EXPECT_EQ(model.DescribeCell(75), "D=3 A=15 (cones 3,0)");
  EXPECT_EQ(model.DescribeCell(0), "D=1 A=0 (cones 0,1)");
  EXPECT_NE(model.DescribeCell(180).find("invalid"), std::string::npos);
  EXPECT_NE(model.DescribeCell(-1).find("invalid"), std::string::npos);
}

}  // namespace
}  // namespace bayes_imitation
