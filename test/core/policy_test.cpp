// Policy: sampling from the cell's Gaussians, clamping, stops, fallback order.
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/inference/policy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/paper_feature_model.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::SectorModel;

std::shared_ptr<const FeatureModelInterface> Paper() {
  return std::make_shared<PaperFeatureModel>();
}

// Cell with exactly the given moments (n = 1000).
void SetCell(CellTable* table, int cell, double v_mean, double v_var, double w_mean,
             double w_var) {
  table->Mutable(cell).translation_mm_s = Welford::FromMoments(1000, v_mean, v_var * 1000);
  table->Mutable(cell).rotation_deg_s = Welford::FromMoments(1000, w_mean, w_var * 1000);
}

Scan NoCellScan() {
  Scan scan;
  scan.ranges_mm.fill(std::numeric_limits<double>::quiet_NaN());
  return scan;
}

// Cell 30 (D - 1) + A of the paper model from D and the cone pair (a, b).
int PaperCell(int d, int a, int b) { return 30 * (d - 1) + PaperFeatureModel::AngleOf(a, b); }

TEST(PolicyTest, SamplingStatisticsMatchTheCell) {
  CellTable table(180);
  SetCell(&table, 75, 300.0, 400.0, 10.0, 25.0);  // sd 20 mm/s and 5 deg/s
  Policy policy(Paper(), table, PolicyOptions{});
  const Scan scan = FarScan({{80, 250}});  // cell 75
  const int kDraws = 100000;
  std::vector<double> v, w;
  for (int i = 0; i < kDraws; ++i) {
    const PolicyDecision d = policy.Decide(scan);
    ASSERT_EQ(d.source, PolicyDecision::Source::kCell);
    ASSERT_EQ(d.scan_cell, 75);
    ASSERT_EQ(d.used_cell, 75);
    v.push_back(d.trans_mm_s);
    w.push_back(d.rot_deg_s);
  }
  // Two-pass sample statistics.
  auto mean_var = [](const std::vector<double>& xs) {
    double sum = 0;
    for (double x : xs) sum += x;
    const double mean = sum / xs.size();
    double sq = 0;
    for (double x : xs) sq += (x - mean) * (x - mean);
    return std::make_pair(mean, sq / xs.size());
  };
  const auto [v_mean, v_var] = mean_var(v);
  const auto [w_mean, w_var] = mean_var(w);
  EXPECT_NEAR(v_mean, 300.0, 0.01 * 300.0);
  EXPECT_NEAR(v_var, 400.0, 0.01 * 400.0);
  EXPECT_NEAR(w_mean, 10.0, 0.01 * 10.0);
  EXPECT_NEAR(w_var, 25.0, 0.01 * 25.0);
}

TEST(PolicyTest, SameSeedSameDecisions) {
  CellTable table(180);
  SetCell(&table, 150, 500.0, 100.0, 0.0, 4.0);
  PolicyOptions options;
  options.seed = 1234;
  Policy a(Paper(), table, options), b(Paper(), table, options);
  options.seed = 99;
  Policy c(Paper(), table, options);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const PolicyDecision da = a.Decide(FarScan()), db = b.Decide(FarScan()), dc = c.Decide(FarScan());
    EXPECT_EQ(da.trans_mm_s, db.trans_mm_s);
    EXPECT_EQ(da.rot_deg_s, db.rot_deg_s);
    differs = differs || da.trans_mm_s != dc.trans_mm_s;
  }
  EXPECT_TRUE(differs);
}

TEST(PolicyTest, ClampsToLimits) {
  CellTable table(180);
  SetCell(&table, 150, 2000.0, 0.0, -500.0, 0.0);
  SetCell(&table, 75, -3000.0, 0.0, 50.0, 0.0);
  Policy defaults(Paper(), table, PolicyOptions{});
  PolicyDecision d = defaults.Decide(FarScan());
  EXPECT_EQ(d.trans_mm_s, 1000.0);
  EXPECT_EQ(d.rot_deg_s, -100.0);
  d = defaults.Decide(FarScan({{80, 250}}));
  EXPECT_EQ(d.trans_mm_s, -1000.0);
  EXPECT_EQ(d.rot_deg_s, 50.0);  // inside the limit: unchanged (variance 0)
  PolicyOptions tight;
  tight.max_trans_mm_s = 300.0;
  tight.max_rot_deg_s = 20.0;
  Policy limited(Paper(), table, tight);
  d = limited.Decide(FarScan({{80, 250}}));
  EXPECT_EQ(d.trans_mm_s, -300.0);
  EXPECT_EQ(d.rot_deg_s, 20.0);
}

TEST(PolicyTest, ScanWithoutCellStops) {
  CellTable table(180);
  SetCell(&table, 150, 500.0, 10.0, 1.0, 1.0);
  Policy policy(Paper(), table, PolicyOptions{});
  const PolicyDecision d = policy.Decide(NoCellScan());
  EXPECT_EQ(d.source, PolicyDecision::Source::kStopNoCell);
  EXPECT_FALSE(d.scan_cell.has_value());
  EXPECT_FALSE(d.used_cell.has_value());
  EXPECT_EQ(d.trans_mm_s, 0.0);
  EXPECT_EQ(d.rot_deg_s, 0.0);
}

TEST(PolicyTest, UnseenCellWithStopFallbackStops) {
  CellTable table(180);
  SetCell(&table, 150, 500.0, 10.0, 1.0, 1.0);
  PolicyOptions options;
  options.fallback = FallbackMode::kStop;
  Policy policy(Paper(), table, options);
  const PolicyDecision d = policy.Decide(FarScan({{80, 250}}));
  EXPECT_EQ(d.source, PolicyDecision::Source::kStopUnseenCell);
  EXPECT_EQ(d.scan_cell, 75);
  EXPECT_FALSE(d.used_cell.has_value());
  EXPECT_EQ(d.trans_mm_s, 0.0);
  EXPECT_EQ(d.rot_deg_s, 0.0);
  EXPECT_EQ(policy.CellUsedFor(75), std::nullopt);
  EXPECT_EQ(policy.CellUsedFor(150), 150);
}

TEST(PolicyTest, EmptyTableWithNearestFallbackStops) {
  Policy policy(Paper(), CellTable(180), PolicyOptions{});
  const PolicyDecision d = policy.Decide(FarScan());
  EXPECT_EQ(d.source, PolicyDecision::Source::kStopUnseenCell);
  EXPECT_EQ(d.scan_cell, 150);
}

TEST(PolicyTest, NearestFallbackUsesTheNearestSeenCell) {
  CellTable table(180);
  SetCell(&table, PaperCell(5, 3, 0), 123.0, 0.0, -7.0, 0.0);
  Policy policy(Paper(), table, PolicyOptions{});
  const PolicyDecision d = policy.Decide(FarScan({{80, 250}}));  // cell 75 = D3 (3,0)
  EXPECT_EQ(d.source, PolicyDecision::Source::kNearestCell);
  EXPECT_EQ(d.scan_cell, 75);
  EXPECT_EQ(d.used_cell, PaperCell(5, 3, 0));
  EXPECT_EQ(d.trans_mm_s, 123.0);
  EXPECT_EQ(d.rot_deg_s, -7.0);
}

// Which of two seen cells the fallback picks for cell 75 (D 3, cones a 3, b 0).
TEST(PolicyTest, FallbackOrderPairs) {
  struct Case {
    const char* why;
    int first, second, expected;
  } cases[] = {
      {"same angle, |dD| tie: smaller D", PaperCell(4, 3, 0), PaperCell(2, 3, 0), PaperCell(2, 3, 0)},
      {"same angle beats other angle", PaperCell(6, 3, 0), PaperCell(3, 3, 1), PaperCell(6, 3, 0)},
      {"same a: b closer to 0", PaperCell(3, 3, 2), PaperCell(3, 3, 1), PaperCell(3, 3, 1)},
      {"same a beats other a", PaperCell(3, 2, 0), PaperCell(6, 3, 5), PaperCell(6, 3, 5)},
      {"|da| tie: smaller a", PaperCell(3, 4, 0), PaperCell(3, 2, 0), PaperCell(3, 2, 0)},
      {"|da| 1 beats |da| 2", PaperCell(1, 5, 0), PaperCell(6, 4, 5), PaperCell(6, 4, 5)},
      {"same (a, b): |dD| before anything", PaperCell(1, 3, 0), PaperCell(3, 3, 4), PaperCell(1, 3, 0)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.why);
    CellTable table(180);
    SetCell(&table, c.first, 1.0, 0.0, 0.0, 0.0);
    SetCell(&table, c.second, 2.0, 0.0, 0.0, 0.0);
    Policy policy(Paper(), table, PolicyOptions{});
    EXPECT_EQ(policy.CellUsedFor(75), c.expected);
    EXPECT_EQ(policy.CellUsedFor(c.first), c.first);
  }
}

// The head of the order for cell 75, by hand from the documented key.
TEST(PolicyTest, NearestCellOrderOfPaperModel) {
  const PaperFeatureModel model;
  const std::vector<int> order = NearestCellOrder(model, 75);
  ASSERT_EQ(order.size(), 179u);
  EXPECT_EQ(std::set<int>(order.begin(), order.end()).size(), 179u);
  EXPECT_EQ(std::count(order.begin(), order.end(), 75), 0);
  const std::vector<int> head = {
      PaperCell(2, 3, 0), PaperCell(4, 3, 0), PaperCell(1, 3, 0), PaperCell(5, 3, 0),
      PaperCell(6, 3, 0),
      // b = 1: D 3, 2, 4, 1, 5, 6
      PaperCell(3, 3, 1), PaperCell(2, 3, 1), PaperCell(4, 3, 1), PaperCell(1, 3, 1),
      PaperCell(5, 3, 1), PaperCell(6, 3, 1),
      // b = 2
      PaperCell(3, 3, 2)};
  EXPECT_EQ(std::vector<int>(order.begin(), order.begin() + head.size()), head);
  // Then (3, 4) at D 3, then (3, 5); the first other-a cell is (2, 0) at D 3.
  EXPECT_EQ(order[17], PaperCell(3, 3, 4));
  EXPECT_EQ(order[23], PaperCell(3, 3, 5));
  EXPECT_EQ(order[29], PaperCell(3, 2, 0));
  EXPECT_EQ(order[30], PaperCell(3, 4, 0));
  EXPECT_THROW(NearestCellOrder(model, 180), std::out_of_range);
}

TEST(PolicyTest, AnotherFeatureModelUsesCellIndexDistance) {
  const SectorModel model;
  EXPECT_EQ(NearestCellOrder(model, 3), (std::vector<int>{2, 4, 1, 5, 0, 6}));
  EXPECT_EQ(NearestCellOrder(model, 0), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  CellTable table(7);
  table.Add(5, 42.0, 1.0);
  Policy policy(std::make_shared<SectorModel>(), table, PolicyOptions{});
  const PolicyDecision d = policy.Decide(FarScan({{80, 300}}));  // beam 80 -> sector 3
  EXPECT_EQ(d.scan_cell, 3);
  EXPECT_EQ(d.used_cell, 5);
  EXPECT_EQ(d.trans_mm_s, 42.0);
}

// The fallback is the first seen cell of NearestCellOrder (its definition),
// for random tables of the paper model and of a model ordered by index (cones:
// 729 cells, no coarse model), thin and dense.
TEST(PolicyTest, FallbackIsFirstSeenCellOfNearestCellOrder) {
  std::mt19937 rng(7);
  for (const char* name : {"paper", "cones"}) {
    const std::shared_ptr<const FeatureModelInterface> model = CreateFeatureModel(name);
    ASSERT_TRUE(model) << name;
    for (double share : {0.02, 0.3, 0.9}) {
      CellTable table(model->CellCount());
      std::bernoulli_distribution seen(share);
      for (int c = 0; c < model->CellCount(); ++c) {
        if (seen(rng)) table.Add(c, 100.0, 10.0);
      }
      const Policy policy(model, table, PolicyOptions{});
      for (int c = 0; c < model->CellCount(); c += (name[0] == 'p' ? 1 : 7)) {
        std::optional<int> expected;
        if (table.At(c).translation_mm_s.n() > 0) {
          expected = c;
        } else {
          for (int candidate : NearestCellOrder(*model, c)) {
            if (table.At(candidate).translation_mm_s.n() > 0) {
              expected = candidate;
              break;
            }
          }
        }
        ASSERT_EQ(policy.CellUsedFor(c), expected) << name << " share " << share << " cell " << c;
      }
    }
  }
}

TEST(PolicyTest, RejectsBadArguments) {
  EXPECT_THROW(Policy(nullptr, CellTable(180), PolicyOptions{}), std::invalid_argument);
  EXPECT_THROW(Policy(Paper(), CellTable(7), PolicyOptions{}), std::invalid_argument);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    PolicyOptions options;
    options.max_trans_mm_s = bad;
    EXPECT_THROW(Policy(Paper(), CellTable(180), options), std::invalid_argument);
    options = PolicyOptions{};
    options.max_rot_deg_s = bad;
    EXPECT_THROW(Policy(Paper(), CellTable(180), options), std::invalid_argument);
  }
}

TEST(PolicyTest, NamesAndParsing) {
  EXPECT_EQ(ToString(PolicyDecision::Source::kCell), "cell");
  EXPECT_EQ(ToString(PolicyDecision::Source::kNearestCell), "nearest_cell");
  EXPECT_EQ(ToString(PolicyDecision::Source::kStopUnseenCell), "stop_unseen_cell");
  EXPECT_EQ(ToString(PolicyDecision::Source::kStopNoCell), "stop_no_cell");
  EXPECT_EQ(ParseFallbackMode("stop"), FallbackMode::kStop);
  EXPECT_EQ(ParseFallbackMode("nearest"), FallbackMode::kNearest);
  EXPECT_EQ(ToString(FallbackMode::kNearest), "nearest");
  EXPECT_EQ(ToString(FallbackMode::kStop), "stop");
  EXPECT_THROW(ParseFallbackMode("random"), std::invalid_argument);
  EXPECT_EQ(PolicyOptions{}.fallback, FallbackMode::kNearest);
  EXPECT_EQ(PolicyOptions{}.max_trans_mm_s, 1000.0);
  EXPECT_EQ(PolicyOptions{}.max_rot_deg_s, 100.0);
}

}  // namespace
}  // namespace bayes_imitation
