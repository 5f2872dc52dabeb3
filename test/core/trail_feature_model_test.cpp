// trail's cells against hand computation (docs/models.md, "trail"): the
// bearing bins, the near classes of hand-made scans, the cell of a
// hand-placed pose at a hand-made map's nodes, the fallback's order and the
// policy's back-off through it. Its map, learning pass and filter are
// place's (localisation_test.cpp).
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/trail_feature_model.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/localisation/place_map.h"

namespace bayes_imitation {
namespace {

using M = TrailFeatureModel;
using localisation::PlaceMap;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Three taught poses: east along y = 0, then at x = 800 heading north.
std::shared_ptr<const PlaceMap> ThreeNodes() {
  auto map = std::make_shared<PlaceMap>();
  map->nodes = {{0.0, 0.0, 0.0}, {400.0, 0.0, 0.0}, {800.0, 0.0, 90.0}};
  return map;
}

Scan Open() {
  Scan scan;
  scan.ranges_mm.fill(3000.0);
  return scan;
}

TEST(TrailFeatureModelTest, BearingBinsByHand) {
  // clamp(lround(b / 10), -4, 4) + 4, halves away from zero.
  EXPECT_EQ(M::BearingBin(0.0), 4);
  EXPECT_EQ(M::BearingBin(4.9), 4);
  EXPECT_EQ(M::BearingBin(5.0), 5);
  EXPECT_EQ(M::BearingBin(-5.0), 3);
  EXPECT_EQ(M::BearingBin(-14.04), 3);
  EXPECT_EQ(M::BearingBin(34.9), 7);
  EXPECT_EQ(M::BearingBin(35.0), 8);   // the outer bins are open
  EXPECT_EQ(M::BearingBin(-170.0), 0);
  EXPECT_EQ(M::BearingBin(350.0), 3);  // normalised first: -10 deg
  EXPECT_EQ(M::BearingBin(kNaN), 4);
}

TEST(TrailFeatureModelTest, NearClassesOfHandMadeScans) {
  Scan scan = Open();
  EXPECT_EQ(M::NearClass(scan), 0);
  scan.ranges_mm[80] = 349.0;  // straight ahead, below 350 mm
  EXPECT_EQ(M::NearClass(scan), 1);
  scan.ranges_mm[80] = 350.0;  // not below
  EXPECT_EQ(M::NearClass(scan), 0);
  scan.ranges_mm[40] = 300.0;  // -40 deg: the front's first beam
  scan.ranges_mm[150] = 100.0;  // and the left much nearer: the front still decides
  EXPECT_EQ(M::NearClass(scan), 1);
  scan.ranges_mm[40] = 3000.0;
  EXPECT_EQ(M::NearClass(scan), 2);  // left near (beam 150 at 100 mm)
  scan.ranges_mm[39] = 99.0;        // the right nearer still: right
  EXPECT_EQ(M::NearClass(scan), 3);
  scan.ranges_mm[39] = 249.0;  // both near, the left nearer
  EXPECT_EQ(M::NearClass(scan), 2);
  scan.ranges_mm[150] = 3000.0;
  EXPECT_EQ(M::NearClass(scan), 3);
  scan.ranges_mm[39] = 250.0;  // a side at 250 mm is not near
  EXPECT_EQ(M::NearClass(scan), 0);
  // Invalid readings are ignored (below 20 mm, NaN); fewer than half valid: no class.
  scan.ranges_mm[80] = 10.0;
  scan.ranges_mm[81] = kNaN;
  EXPECT_EQ(M::NearClass(scan), 0);
  for (int i = 0; i < 81; ++i) scan.ranges_mm[static_cast<size_t>(i)] = kNaN;
  EXPECT_FALSE(M::NearClass(scan));  // 79 of 161 valid
}

TEST(TrailFeatureModelTest, TheCellOfAHandPlacedPose) {
  const std::shared_ptr<const PlaceMap> map = ThreeNodes();
  // (400, 100, 0): nearest node 1 (100 mm); the trail ahead is node 1 + 400 mm
  // east = (800, 0), in the robot's frame (400, -100): bearing atan2(-100, 400)
  // = -14.04 deg -> bin 3. Open scan: class 0. cell = 9 (4 * 1 + 0) + 3 = 39.
  std::optional<M::TrailBins> bins = M::BinsOf(*map, {400.0, 100.0, 0.0}, 0);
  ASSERT_TRUE(bins);
  EXPECT_EQ(bins->node, 1);
  EXPECT_EQ(bins->bearing, 3);
  EXPECT_EQ(M::PlaceCell(*map, {400.0, 100.0, 0.0}, Open()), 39);
  // (0, 0, 90): node 0 costs 0 + 10 x 90 = 900, node 1 400 + 900, node 2
  // 800 + 0 = 800: node 2. Its trail ahead (800, 400) is (400, -800) in the
  // robot's frame: bearing -63.4 deg -> bin 0. Left near: cell 9 (4 * 2 + 2) + 0 = 90.
  bins = M::BinsOf(*map, {0.0, 0.0, 90.0}, 2);
  ASSERT_TRUE(bins);
  EXPECT_EQ(bins->node, 2);
  EXPECT_EQ(bins->bearing, 0);
  EXPECT_EQ(M::CellOf(*bins), 90);
  // Heading straight at the trail ahead: (400, 0, 0) -> node 1, bearing 0 -> bin 4.
  EXPECT_EQ(M::PlaceCell(*map, {400.0, 0.0, 0.0}, Open()), 9 * 4 + 4);
  // No nodes, no cell; no valid scan, no cell.
  EXPECT_FALSE(M::PlaceCell(PlaceMap(), {0.0, 0.0, 0.0}, Open()));
  Scan blind;
  blind.ranges_mm.fill(kNaN);
  EXPECT_FALSE(M::PlaceCell(*map, {0.0, 0.0, 0.0}, blind));
  // Round trip of the layout, and the count: 128 x 4 x 9.
  EXPECT_EQ(M().CellCount(), 4608);
  for (int cell : {0, 39, 90, 4607}) EXPECT_EQ(M::CellOf(M::BinsOfCell(cell)), cell);
  const M::TrailBins last = M::BinsOfCell(4607);
  EXPECT_EQ(last.node, 127);
  EXPECT_EQ(last.near, 3);
  EXPECT_EQ(last.bearing, 8);
}

TEST(TrailFeatureModelTest, DescriptionNamesNodeBearingAndClass) {
  const M model(ThreeNodes());
  EXPECT_EQ(model.DescribeCell(39), "node 1 at (400, 0 mm, 0 deg), trail ahead at -15..-5 deg, clear");
  EXPECT_EQ(model.DescribeCell(90), "node 2 at (800, 0 mm, 90 deg), trail ahead at ..-35 deg, left near");
  EXPECT_EQ(model.DescribeCell(9 * 4 * 5 + 9 * 1 + 8), "node 5, trail ahead at 35.. deg, front near");
  EXPECT_EQ(model.DescribeCell(4608), "invalid cell 4608");
}

TEST(TrailFeatureModelTest, FallbackCostAndTheBackOffOrder) {
  const M model(ThreeNodes());
  const int c = M::CellOf({1, 4, 0});  // node 1, trail straight ahead, clear
  // Same node: 150 mm per bearing bin, 600 mm for another class.
  EXPECT_DOUBLE_EQ(model.FallbackCost(c, M::CellOf({1, 6, 0})), 300.0);
  EXPECT_DOUBLE_EQ(model.FallbackCost(c, M::CellOf({1, 4, 1})), 600.0);
  // Node 0: 400 mm away, same heading; node 2: 400 mm + 10 x 90 deg = 1300 mm.
  EXPECT_DOUBLE_EQ(model.FallbackCost(c, M::CellOf({0, 4, 0})), 400.0);
  EXPECT_DOUBLE_EQ(model.FallbackCost(c, M::CellOf({2, 3, 1})), 1300.0 + 150.0 + 600.0);
  // A node the map does not have is last.
  EXPECT_GT(model.FallbackCost(c, M::CellOf({7, 4, 0})), 1e5);
  EXPECT_TRUE(model.NearerCell(c, M::CellOf({1, 6, 0}), M::CellOf({0, 4, 0})));
  // Ties go to the smaller cell: bins 3 and 5 both cost 150.
  EXPECT_TRUE(model.NearerCell(c, M::CellOf({1, 3, 0}), M::CellOf({1, 5, 0})));

  // The policy backs off along that order: seen are (1, 6, 0), (0, 4, 0) and
  // (2, 4, 0). Unseen (1, 4, 0) draws from (1, 6, 0) (300 < 400); unseen
  // (1, 1, 0) from (1, 6, 0) too (750 < 400 + 450); unseen (0, 0, 0) from (0, 4, 0) (600).
  const auto shared = std::make_shared<const M>(ThreeNodes());
  CellTable table(shared->CellCount());
  table.Add(M::CellOf({1, 6, 0}), 100.0, -20.0);
  table.Add(M::CellOf({0, 4, 0}), 300.0, 0.0);
  table.Add(M::CellOf({2, 4, 0}), 300.0, 0.0);
  const Policy policy(shared, table, PolicyOptions());
  EXPECT_EQ(policy.CellUsedFor(c), M::CellOf({1, 6, 0}));
  EXPECT_EQ(policy.CellUsedFor(M::CellOf({1, 1, 0})), M::CellOf({1, 6, 0}));
  EXPECT_EQ(policy.CellUsedFor(M::CellOf({0, 0, 0})), M::CellOf({0, 4, 0}));
  EXPECT_EQ(policy.CellUsedFor(M::CellOf({2, 4, 0})), M::CellOf({2, 4, 0}));  // seen: itself
}

TEST(TrailFeatureModelTest, TheMapRidesInTheLearnedText) {
  const M empty;
  EXPECT_EQ(empty.LearnedText(), "");
  const M model(ThreeNodes());
  const std::shared_ptr<const FeatureModelInterface> back = empty.WithLearnedText(model.LearnedText());
  ASSERT_EQ(back->Name(), "trail");
  const auto& map = dynamic_cast<const M&>(*back).map();
  ASSERT_EQ(map.nodes.size(), 3u);
  EXPECT_DOUBLE_EQ(map.nodes[2].theta_deg, 90.0);
  EXPECT_TRUE(SameFeatureModel(empty, *back));
  EXPECT_THROW(M(nullptr), std::invalid_argument);
  EXPECT_FALSE(empty.Cell(Open()));  // the place needs the filter or the learning pass
  EXPECT_TRUE(empty.NeedsOdometry());
  EXPECT_EQ(empty.Coarse(), nullptr);
}

}  // namespace
}  // namespace bayes_imitation
