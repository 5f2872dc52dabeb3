// The policy and learner steps of the models beyond the paper
// (docs/models.md): back-off to a coarse model, mixture components, the
// step context and per-run trackers. Small hand-made models, so every
// expectation is computed by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/inference/backoff_chain.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/runtime/session.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::MakeRecord;

// The scan's "key": reading 0 in metres, rounded (0..3), so tests pick a cell
// with FarScan({{0, 1000 * key}}) ... and keys above 3 give no cell.
std::optional<int> Key(const Scan& scan) {
  const int key = static_cast<int>(std::lround(scan.ranges_mm[0] / 1000.0));
  if (key < 0 || key > 3) return std::nullopt;
  return key;
}
Scan KeyScan(int key) { return FarScan({{0, 1000.0 * key}}); }

// Two coarse cells: key / 2.
class CoarseModel : public FeatureModelInterface {
 public:
  std::string Name() const override { return "coarse2"; }
  int CellCount() const override { return 2; }
  std::optional<int> Cell(const Scan& scan) const override {
    const std::optional<int> k = Key(scan);
    if (!k) return std::nullopt;
    return *k / 2;
  }
  std::string DescribeCell(int cell) const override { return "coarse " + std::to_string(cell); }
};

// Four fine cells (the key) refining CoarseModel: CoarseCell(c) = c / 2.
class FineModel : public FeatureModelInterface {
 public:
  std::string Name() const override { return "fine4"; }
  int CellCount() const override { return 4; }
  std::optional<int> Cell(const Scan& scan) const override { return Key(scan); }
  std::string DescribeCell(int cell) const override { return "fine " + std::to_string(cell); }
  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return coarse_; }
  int CoarseCell(int cell) const override { return cell / 2; }

 private:
  std::shared_ptr<const FeatureModelInterface> coarse_ = std::make_shared<CoarseModel>();
};

// Two keys (0, 1) x three components by the sign of the taught rotation:
// cell = 3 key + component. No coarse model.
class MixModel : public FeatureModelInterface {
 public:
  std::string Name() const override { return "mix"; }
  int CellCount() const override { return 6; }
  std::optional<int> Cell(const Scan& scan) const override {
    const std::optional<int> k = Key(scan);
    if (!k || *k > 1) return std::nullopt;
    return 3 * *k;
  }
  std::string DescribeCell(int cell) const override { return "mix " + std::to_string(cell); }
  int Components() const override { return 3; }
  int Component(const Velocities& taught) const override {
    return taught.rot_deg_s < -5 ? 0 : taught.rot_deg_s > 5 ? 2 : 1;
  }
};

// The cell is 1 when the context has a previous action, else 0; 2 when
// run_time_s >= 10.
class ContextModel : public FeatureModelInterface {
 public:
  std::string Name() const override { return "context3"; }
  int CellCount() const override { return 3; }
  std::optional<int> Cell(const Scan& scan) const override { return Cell(scan, StepContext()); }
  std::optional<int> Cell(const Scan&, const StepContext& context) const override {
    if (context.run_time_s >= 10.0) return 2;
    return context.previous ? 1 : 0;
  }
  std::string DescribeCell(int cell) const override { return std::to_string(cell); }
};

// A tracker that counts its updates and returns count % 2.
class CountingModel : public FeatureModelInterface {
 public:
  class Tracker : public CellTrackerInterface {
   public:
    std::optional<int> Update(const Scan&, const StepContext&) override { return count_++ % 2; }
    std::string Describe() const override { return "updates " + std::to_string(count_); }

   private:
    int count_ = 0;
  };
  std::string Name() const override { return "counting"; }
  int CellCount() const override { return 2; }
  std::optional<int> Cell(const Scan&) const override { return 0; }
  std::string DescribeCell(int cell) const override { return std::to_string(cell); }
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable&) const override {
    return std::make_unique<Tracker>();
  }
};

void AddTimes(CellTable* table, int cell, int n, double v, double w) {
  for (int i = 0; i < n; ++i) table->Add(cell, v, w);
}

// Fine cell 0: 10 x (100 mm/s, 10 deg/s); fine cell 1: 2 x (300, 0);
// cells 2, 3 unseen.
CellTable FineTable() {
  CellTable table(4);
  AddTimes(&table, 0, 10, 100.0, 10.0);
  AddTimes(&table, 1, 2, 300.0, 0.0);
  return table;
}

TEST(CoarseTableTest, IsTheExactMergeOfTheFineCells) {
  const CellTable coarse = CoarseTable(FineModel(), FineTable());
  ASSERT_EQ(coarse.CellCount(), 2);
  const CellStats& c0 = coarse.At(0);
  // 12 samples: translation mean (10 * 100 + 2 * 300) / 12 = 133.33...,
  // M2 = 10 (100 - 133.33)^2 + 2 (300 - 133.33)^2 = 11111.1 + 55555.6 = 66666.67.
  EXPECT_EQ(c0.translation_mm_s.n(), 12);
  EXPECT_NEAR(c0.translation_mm_s.mean(), 1600.0 / 12.0, 1e-9);
  EXPECT_NEAR(c0.translation_mm_s.m2(), 10 * std::pow(100 - 1600.0 / 12, 2) + 2 * std::pow(300 - 1600.0 / 12, 2),
              1e-6);
  // Rotation: mean 100 / 12 = 8.33.
  EXPECT_NEAR(c0.rotation_deg_s.mean(), 100.0 / 12.0, 1e-9);
  EXPECT_EQ(coarse.At(1).translation_mm_s.n(), 0);
}

TEST(CoarseTableTest, RejectsAModelWithoutCoarseOrAWrongTable) {
  EXPECT_THROW(CoarseTable(CoarseModel(), CellTable(2)), std::invalid_argument);
  EXPECT_THROW(CoarseTable(FineModel(), CellTable(3)), std::invalid_argument);
}

// Back-off when a fine cell has fewer than 5 samples (--backoff 5).
PolicyOptions BackOff5() {
  PolicyOptions options;
  options.backoff_min_samples = 5;
  return options;
}

TEST(BackOffTest, AThickFineCellIsUsedItself) {
  Policy policy(std::make_shared<FineModel>(), FineTable(), BackOff5());
  const PolicyDecision d = policy.Decide(KeyScan(0));  // cell 0 has 10 >= 5 samples
  EXPECT_EQ(d.source, PolicyDecision::Source::kCell);
  EXPECT_EQ(d.used_cell, 0);
  EXPECT_FALSE(d.used_coarse_cell);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 100.0);  // sd 0
  EXPECT_DOUBLE_EQ(d.rot_deg_s, 10.0);
}

TEST(BackOffTest, AThinFineCellDrawsFromItsCoarseCell) {
  Policy policy(std::make_shared<FineModel>(), FineTable(), BackOff5());
  // Cell 1 has 2 < 5 samples: coarse cell 0 (mean 133.33, sd sqrt(66666.67 / 12) = 74.5).
  double sum = 0.0;
  const int draws = 4000;
  for (int i = 0; i < draws; ++i) {
    const PolicyDecision d = policy.Decide(KeyScan(1));
    ASSERT_EQ(d.source, PolicyDecision::Source::kBackOff);
    ASSERT_EQ(d.used_coarse_cell, 0);
    ASSERT_FALSE(d.used_cell);
    sum += d.trans_mm_s;
  }
  // The mean of 4000 draws has sd 74.5 / sqrt(4000) = 1.18: 5 is > 4 sd.
  EXPECT_NEAR(sum / draws, 1600.0 / 12.0, 5.0);
  EXPECT_FALSE(policy.CellUsedFor(1));
  EXPECT_EQ(policy.CellUsedFor(0), 0);
}

TEST(BackOffTest, TheDefaultUsesEverySeenFineCell) {
  EXPECT_EQ(PolicyOptions().backoff_min_samples, 1);
  Policy policy(std::make_shared<FineModel>(), FineTable(), PolicyOptions());
  const PolicyDecision d = policy.Decide(KeyScan(1));
  EXPECT_EQ(d.source, PolicyDecision::Source::kCell);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 300.0);
}

TEST(BackOffTest, AnUnseenCoarseCellFallsBackToTheNearestCoarseCell) {
  Policy nearest(std::make_shared<FineModel>(), FineTable(), PolicyOptions());
  // Key 3: fine cell 3 unseen, coarse cell 1 unseen, nearest coarse cell 0.
  const PolicyDecision d = nearest.Decide(KeyScan(3));
  EXPECT_EQ(d.source, PolicyDecision::Source::kNearestCell);
  EXPECT_EQ(d.used_coarse_cell, 0);
  PolicyOptions stop_options;
  stop_options.fallback = FallbackMode::kStop;
  Policy stop(std::make_shared<FineModel>(), FineTable(), stop_options);
  const PolicyDecision s = stop.Decide(KeyScan(3));
  EXPECT_EQ(s.source, PolicyDecision::Source::kStopUnseenCell);
  EXPECT_EQ(s.trans_mm_s, 0.0);
}

// A chain of back-off levels: four fine cells (the key) -> two middle cells
// (key / 2) -> one top cell.
class TopModel : public FeatureModelInterface {
 public:
  std::string Name() const override { return "top1"; }
  int CellCount() const override { return 1; }
  std::optional<int> Cell(const Scan& scan) const override { return Key(scan) ? std::optional<int>(0) : std::nullopt; }
  std::string DescribeCell(int cell) const override { return "top " + std::to_string(cell); }
};
class MiddleModel : public CoarseModel {
 public:
  std::string Name() const override { return "middle2"; }
  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return top_; }
  int CoarseCell(int cell) const override {
    (void)cell;
    return 0;
  }

 private:
  std::shared_ptr<const FeatureModelInterface> top_ = std::make_shared<TopModel>();
};
class ChainModel : public FineModel {
 public:
  std::string Name() const override { return "chain4"; }
  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return middle_; }

 private:
  std::shared_ptr<const FeatureModelInterface> middle_ = std::make_shared<MiddleModel>();
};

// Fine cell 2: three samples (300, 0); fine cell 0: one sample (100, 10).
CellTable ChainTable() {
  CellTable t(4);
  for (int i = 0; i < 3; ++i) t.Add(2, 300.0, 0.0);
  t.Add(0, 100.0, 10.0);
  return t;
}

TEST(BackOffTest, AChainBacksOffLevelByLevel) {
  Policy policy(std::make_shared<ChainModel>(), ChainTable(), PolicyOptions());
  // Key 2: its own cell (sd 0: exactly 300).
  PolicyDecision d = policy.Decide(KeyScan(2));
  EXPECT_EQ(d.source, PolicyDecision::Source::kCell);
  EXPECT_EQ(d.backoff_level, 0);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 300.0);
  // Key 3: fine cell 3 unseen; middle cell 1 = fine 2 + 3: three samples of 300.
  d = policy.Decide(KeyScan(3));
  EXPECT_EQ(d.source, PolicyDecision::Source::kBackOff);
  EXPECT_EQ(d.backoff_level, 1);
  EXPECT_EQ(d.used_coarse_cell, 1);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 300.0);
  // Key 1: fine cell 1 unseen; middle cell 0 = fine 0 + 1: the one sample (100, 10).
  d = policy.Decide(KeyScan(1));
  EXPECT_EQ(d.backoff_level, 1);
  EXPECT_EQ(d.used_coarse_cell, 0);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 100.0);
  EXPECT_DOUBLE_EQ(d.rot_deg_s, 10.0);
}

TEST(BackOffTest, AThinMiddleLevelBacksOffToTheTop) {
  // With 2 samples at least: fine 2 (3 samples) is used; fine 0 (1) and its
  // middle cell 0 (1) are thin, so key 0 draws from the top cell, the merge
  // of all four: n 4, mean (3 x 300 + 100) / 4 = 250.
  PolicyOptions options;
  options.backoff_min_samples = 2;
  Policy policy(std::make_shared<ChainModel>(), ChainTable(), options);
  EXPECT_EQ(policy.Decide(KeyScan(2)).source, PolicyDecision::Source::kCell);
  double sum = 0.0;
  const int draws = 4000;
  for (int i = 0; i < draws; ++i) {
    const PolicyDecision d = policy.Decide(KeyScan(0));
    ASSERT_EQ(d.source, PolicyDecision::Source::kBackOff);
    ASSERT_EQ(d.backoff_level, 2);
    ASSERT_EQ(d.used_coarse_cell, 0);
    sum += d.trans_mm_s;
  }
  // sd of the top cell: sqrt((3 x 50^2 + 150^2) / 4) = 86.6; of the mean of
  // 4000 draws 1.37: 6 is > 4 sd.
  EXPECT_NEAR(sum / draws, 250.0, 6.0);
  // An empty table: the top cell is unseen too, and with no seen cell at
  // all the policy stops.
  Policy empty(std::make_shared<ChainModel>(), CellTable(4), PolicyOptions());
  EXPECT_EQ(empty.Decide(KeyScan(1)).source, PolicyDecision::Source::kStopUnseenCell);
}

// FineModel whose tracker names key 3 - k as the near cell of key k.
class NearModel : public FineModel {
 public:
  class Tracker : public CellTrackerInterface {
   public:
    std::optional<int> Update(const Scan& scan, const StepContext&) override {
      key_ = Key(scan);
      return key_;
    }
    std::vector<int> NearCells() const override {
      return key_ ? std::vector<int>{3 - *key_} : std::vector<int>{};
    }

   private:
    std::optional<int> key_;
  };
  std::string Name() const override { return "near4"; }
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable&) const override {
    return std::make_unique<Tracker>();
  }
};

TEST(NearCellTest, AThinCellUsesATaughtNearCellBeforeBackingOff) {
  EXPECT_EQ(PolicyOptions().near_min_samples, 3);
  // Fine 0: three of (200, 5); fine 1 and 3 unseen; fine 2: one of (300, 0).
  CellTable t(4);
  AddTimes(&t, 0, 3, 200.0, 5.0);
  t.Add(2, 300.0, 0.0);
  Policy policy(std::make_shared<NearModel>(), t, PolicyOptions());
  // Key 3: unseen, its near cell 0 has 3 samples: exactly (200, 5).
  PolicyDecision d = policy.Decide(KeyScan(3));
  EXPECT_EQ(d.source, PolicyDecision::Source::kNearCell);
  EXPECT_EQ(d.used_cell, 0);
  EXPECT_EQ(d.backoff_level, 0);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 200.0);
  EXPECT_DOUBLE_EQ(d.rot_deg_s, 5.0);
  EXPECT_EQ(ToString(d.source), "near_cell");
  // Key 1: unseen, its near cell 2 has 1 < 3 samples: it backs off to
  // coarse cell 0 = fine 0 + 1, three of (200, 5).
  d = policy.Decide(KeyScan(1));
  EXPECT_EQ(d.source, PolicyDecision::Source::kBackOff);
  EXPECT_EQ(d.used_coarse_cell, 0);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 200.0);
  // With near_min_samples 1 near cell 2 decides: exactly 300.
  PolicyOptions one;
  one.near_min_samples = 1;
  Policy any(std::make_shared<NearModel>(), t, one);
  d = any.Decide(KeyScan(1));
  EXPECT_EQ(d.source, PolicyDecision::Source::kNearCell);
  EXPECT_EQ(d.used_cell, 2);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 300.0);
  // Key 0: its own cell (taught) whatever the near cell.
  d = policy.Decide(KeyScan(0));
  EXPECT_EQ(d.source, PolicyDecision::Source::kCell);
  // Switched off, key 3 backs off: coarse cell 1 = fine 2 + 3, one of (300, 0).
  PolicyOptions off;
  off.near_cells = false;
  Policy without(std::make_shared<NearModel>(), t, off);
  d = without.Decide(KeyScan(3));
  EXPECT_EQ(d.source, PolicyDecision::Source::kBackOff);
  EXPECT_EQ(d.used_coarse_cell, 1);
  EXPECT_DOUBLE_EQ(d.trans_mm_s, 300.0);
  // With --backoff 4 every fine cell is thin, near cells too: key 3 backs
  // off to coarse 1 (1 sample, thin, the last level: used as it is seen).
  PolicyOptions b3;
  b3.backoff_min_samples = 4;
  Policy thin(std::make_shared<NearModel>(), t, b3);
  EXPECT_EQ(thin.Decide(KeyScan(3)).source, PolicyDecision::Source::kBackOff);
}

// The shared near-cell rule (policy and explain), by hand: the first listed
// cell inside the table with at least min_samples; -1 and 7 are outside.
TEST(NearCellTest, FirstTaughtNearCellByHand) {
  CellTable t(4);
  AddTimes(&t, 0, 2, 200.0, 5.0);
  t.Add(2, 300.0, 0.0);
  EXPECT_EQ(FirstTaughtNearCell(t, {-1, 7, 2, 0}, 1), 2);
  EXPECT_EQ(FirstTaughtNearCell(t, {-1, 7, 2, 0}, 2), 0);
  EXPECT_EQ(FirstTaughtNearCell(t, {-1, 7, 2, 0}, 3), -1);
  EXPECT_EQ(FirstTaughtNearCell(t, {}, 1), -1);
}

// The shared walk (policy and explain): the chain's tables by hand and which
// level each key resolves to, with the thin levels walked past.
TEST(BackOffTest, TheChainAndItsWalkByHand) {
  const auto model = std::make_shared<ChainModel>();
  const std::vector<BackOffLevel> chain = BackOffChain(model, ChainTable());
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].model->Name(), "middle2");
  EXPECT_EQ(chain[1].model->Name(), "top1");
  // Middle cell 0 = fine 0 + 1 (one sample), middle 1 = fine 2 + 3 (three); top 0 = all four.
  EXPECT_EQ(chain[0].table.At(0).translation_mm_s.n(), 1);
  EXPECT_EQ(chain[0].table.At(1).translation_mm_s.n(), 3);
  EXPECT_EQ(chain[1].table.At(0).translation_mm_s.n(), 4);
  EXPECT_DOUBLE_EQ(chain[1].table.At(0).translation_mm_s.mean(), 250.0);
  std::vector<BackOffStep> passed;
  // At least 2: key 2 (3 samples) is its own cell; key 3 (0) backs off to middle 1 (3);
  // key 0 (1) passes middle 0 (1, thin) and ends at the top cell.
  BackOffStep at = ResolveBackOff(*model, ChainTable(), chain, 2, 2, &passed);
  EXPECT_EQ(at.level, 0);
  EXPECT_EQ(at.cell, 2);
  at = ResolveBackOff(*model, ChainTable(), chain, 3, 2, &passed);
  EXPECT_EQ(at.level, 1);
  EXPECT_EQ(at.cell, 1);
  EXPECT_TRUE(passed.empty());
  at = ResolveBackOff(*model, ChainTable(), chain, 0, 2, &passed);
  EXPECT_EQ(at.level, 2);
  EXPECT_EQ(at.cell, 0);
  ASSERT_EQ(passed.size(), 1u);
  EXPECT_EQ(passed[0].level, 1);
  EXPECT_EQ(passed[0].cell, 0);
  // The last level is where the walk ends, seen or not (the caller's fallback decides there).
  passed.clear();
  at = ResolveBackOff(*model, CellTable(4), BackOffChain(model, CellTable(4)), 1, 1, &passed);
  EXPECT_EQ(at.level, 2);
  EXPECT_EQ(passed.size(), 1u);
  // A model without a coarse model has no chain: every cell is its own.
  EXPECT_TRUE(BackOffChain(std::make_shared<TopModel>(), CellTable(1)).empty());
  at = ResolveBackOff(TopModel(), CellTable(1), {}, 0, 5);
  EXPECT_EQ(at.level, 0);
  EXPECT_EQ(at.cell, 0);
}

TEST(BackOffTest, RejectsMinSamplesBelowOne) {
  PolicyOptions options;
  options.backoff_min_samples = 0;
  EXPECT_THROW(Policy(std::make_shared<FineModel>(), FineTable(), options), std::invalid_argument);
}

TEST(MixtureTest, LearningPutsASampleIntoItsComponent) {
  Learner learner(std::make_shared<MixModel>());
  EXPECT_TRUE(learner.Add(KeyScan(1), StepContext(), 200.0, -20.0));  // 3 * 1 + 0
  EXPECT_TRUE(learner.Add(KeyScan(1), StepContext(), 200.0, 0.0));    // 3 * 1 + 1
  EXPECT_TRUE(learner.Add(KeyScan(1), StepContext(), 200.0, 5.01));   // 3 * 1 + 2
  EXPECT_TRUE(learner.Add(KeyScan(0), 200.0, 20.0));                  // 3 * 0 + 2
  EXPECT_EQ(learner.table().At(3).translation_mm_s.n(), 1);
  EXPECT_EQ(learner.table().At(4).translation_mm_s.n(), 1);
  EXPECT_EQ(learner.table().At(5).translation_mm_s.n(), 1);
  EXPECT_EQ(learner.table().At(2).translation_mm_s.n(), 1);
  EXPECT_FALSE(learner.Add(KeyScan(3), StepContext(), 200.0, 0.0));
}

// Draws `draws` decisions on key 0 and counts them per component (the
// component is told by its rotation: -20, 0 or +20 deg/s with sd 0).
std::vector<int> ComponentCounts(const CellTable& table, int draws) {
  Policy policy(std::make_shared<MixModel>(), table, PolicyOptions());
  std::vector<int> counts(3, 0);
  for (int i = 0; i < draws; ++i) {
    const PolicyDecision d = policy.Decide(KeyScan(0));
    EXPECT_EQ(d.source, PolicyDecision::Source::kCell);
    EXPECT_EQ(d.scan_cell, 0);
    const int k = d.rot_deg_s < -10 ? 0 : d.rot_deg_s > 10 ? 2 : 1;
    EXPECT_EQ(d.used_cell, k);
    ++counts[k];
  }
  return counts;
}

TEST(MixtureTest, DrawsComponentsByWeight) {
  CellTable table(6);
  AddTimes(&table, 0, 60, 200.0, -20.0);
  AddTimes(&table, 1, 30, 200.0, 0.0);
  AddTimes(&table, 2, 10, 200.0, 20.0);  // 10 % of 100: kept
  const std::vector<int> counts = ComponentCounts(table, 10000);
  // Binomial sd for p = 0.6 / 0.3 / 0.1 over 10000: 49, 46, 30; tolerance > 4 sd.
  EXPECT_NEAR(counts[0], 6000, 200);
  EXPECT_NEAR(counts[1], 3000, 200);
  EXPECT_NEAR(counts[2], 1000, 150);
}

TEST(MixtureTest, DropsComponentsBelowTheShareOrCount) {
  CellTable table(6);
  AddTimes(&table, 0, 60, 200.0, -20.0);
  AddTimes(&table, 1, 30, 200.0, 0.0);
  AddTimes(&table, 2, 9, 200.0, 20.0);  // 9 / 99 = 9.1 % < 10 %: dropped
  const std::vector<int> counts = ComponentCounts(table, 9000);
  // Kept: 60 and 30, so 2/3 and 1/3 (binomial sd 45).
  EXPECT_EQ(counts[2], 0);
  EXPECT_NEAR(counts[0], 6000, 200);
  CellTable few(6);
  AddTimes(&few, 0, 2, 200.0, -20.0);  // 2 < mixture_min_samples = 3: dropped
  AddTimes(&few, 1, 3, 200.0, 0.0);
  const std::vector<int> only = ComponentCounts(few, 500);
  EXPECT_EQ(only[1], 500);
}

TEST(StepContextTest, TheSessionPassesThePreviousActionAndTheRunClock) {
  CellTable table(3);
  AddTimes(&table, 0, 1, 100.0, 0.0);
  AddTimes(&table, 1, 1, 200.0, 0.0);
  AddTimes(&table, 2, 1, 300.0, 0.0);
  Session session(std::make_unique<Policy>(std::make_shared<ContextModel>(), table, PolicyOptions()),
                  SessionOptions());
  const Scan scan = KeyScan(0);
  StepInput input;
  input.scan = &scan;
  const auto cell_at = [&](double time_s) {
    input.time_s = time_s;
    return session.Step(input).decision->scan_cell;
  };
  EXPECT_EQ(cell_at(5.0), 0);  // first step: no previous action
  EXPECT_EQ(cell_at(5.1), 1);  // then the command in force (the last decision) is the previous one
  for (double t = 5.5; t < 14.9; t += 0.5) EXPECT_EQ(cell_at(t), 1) << t;
  EXPECT_EQ(cell_at(15.0), 2);  // 10 s after the run's first scan
  EXPECT_EQ(cell_at(16.5), 0);  // 1.5 s after the last step: a new run, no previous action
  EXPECT_EQ(cell_at(17.0), 1);
  Policy policy(std::make_shared<ContextModel>(), table, PolicyOptions());
  StepContext explicit_context;  // the caller's context is the one used
  explicit_context.run_time_s = 12.0;
  EXPECT_EQ(policy.Decide(scan, explicit_context).scan_cell, 2);
  EXPECT_EQ(policy.Decide(scan, StepContext()).scan_cell, 0);
}

TEST(StepContextTest, EachPolicyHasItsOwnTracker) {
  CellTable table(2);
  AddTimes(&table, 0, 1, 100.0, 0.0);
  AddTimes(&table, 1, 1, 200.0, 0.0);
  Policy a(std::make_shared<CountingModel>(), table, PolicyOptions());
  Policy b(std::make_shared<CountingModel>(), table, PolicyOptions());
  EXPECT_EQ(a.Decide(KeyScan(0)).scan_cell, 0);
  EXPECT_EQ(a.Decide(KeyScan(0)).scan_cell, 1);
  EXPECT_EQ(b.Decide(KeyScan(0)).scan_cell, 0);
  EXPECT_EQ(a.TrackerState(), "updates 2");
  EXPECT_EQ(b.TrackerState(), "updates 1");
  Policy stateless(std::make_shared<FineModel>(), FineTable(), PolicyOptions());
  EXPECT_EQ(stateless.TrackerState(), "");
}

TEST(LogContextTest, RunsStartAtTheFirstRecordAGapOrTimeGoingBack) {
  LogContext context(1.0);
  ScanLogRecord r = MakeRecord(1, 10.0, KeyScan(0), 100.0, 5.0);
  r.robot_global = {1.0, 2.0, 3.0};
  StepContext c = context.Next(r);
  EXPECT_FALSE(c.previous);
  EXPECT_DOUBLE_EQ(c.run_time_s, 0.0);
  ASSERT_TRUE(c.odometry);
  EXPECT_DOUBLE_EQ(c.odometry->y_mm, 2.0);

  c = context.Next(MakeRecord(2, 10.5, KeyScan(0), 200.0, -7.0));
  ASSERT_TRUE(c.previous);
  EXPECT_DOUBLE_EQ(c.previous->trans_mm_s, 100.0);
  EXPECT_DOUBLE_EQ(c.previous->rot_deg_s, 5.0);
  EXPECT_DOUBLE_EQ(c.run_time_s, 0.5);

  c = context.Next(MakeRecord(3, 11.5, KeyScan(0), 0.0, 0.0));  // gap 1.0: not more than 1 s
  ASSERT_TRUE(c.previous);
  EXPECT_DOUBLE_EQ(c.previous->rot_deg_s, -7.0);
  EXPECT_DOUBLE_EQ(c.run_time_s, 1.5);

  c = context.Next(MakeRecord(4, 12.6, KeyScan(0), 0.0, 0.0));  // gap 1.1 s: a new run
  EXPECT_FALSE(c.previous);
  EXPECT_DOUBLE_EQ(c.run_time_s, 0.0);

  c = context.Next(MakeRecord(5, 12.0, KeyScan(0), 0.0, 0.0));  // time goes back: a new run
  EXPECT_FALSE(c.previous);
  EXPECT_DOUBLE_EQ(c.run_time_s, 0.0);
}

// A log with the recorder's run clock (runTime:): a gap (an operator's
// takeover: the robot drove alone meanwhile) no longer restarts the run
// time, as in teach in process; the previous action is still unknown after
// the gap.
TEST(LogContextTest, TheRecordersRunTimeGoesOnAcrossAGap) {
  LogContext context(1.0);
  ScanLogRecord r = MakeRecord(1, 10.0, KeyScan(0), 100.0, 5.0);
  r.run_time_s = 0.0;
  EXPECT_DOUBLE_EQ(context.Next(r).run_time_s, 0.0);
  r = MakeRecord(2, 25.0, KeyScan(0), 100.0, 5.0);  // 15 s later: a takeover
  r.run_time_s = 15.0;
  const StepContext c = context.Next(r);
  EXPECT_DOUBLE_EQ(c.run_time_s, 15.0);
  EXPECT_FALSE(c.previous);
  EXPECT_TRUE(context.new_run());  // still a segment of its own
}

TEST(LogContextTest, LearnSessionLearnsWithTheRebuiltContext) {
  // ContextModel: cell 0 for a run's first record, 1 after, 2 from 10 s on.
  std::vector<ScanLogRecord> records = {MakeRecord(1, 0.0, KeyScan(0), 100.0, 0.0),
                                        MakeRecord(2, 0.5, KeyScan(0), 100.0, 0.0),
                                        MakeRecord(3, 10.2, KeyScan(0), 100.0, 0.0),  // gap: new run
                                        MakeRecord(4, 10.7, KeyScan(0), 100.0, 0.0)};
  testing_util::VectorSource source("mem", records);
  Model model(std::make_shared<ContextModel>());
  LearnSession(&source, &model);
  EXPECT_EQ(model.table.At(0).translation_mm_s.n(), 2);
  EXPECT_EQ(model.table.At(1).translation_mm_s.n(), 2);
  EXPECT_EQ(model.table.At(2).translation_mm_s.n(), 0);
}

// For every model that refines the paper's, merging its fine cells per paper
// cell gives the paper model learned from the same samples: the same counts,
// means and M2 (to rounding), whatever the context.
TEST(CoarseTableTest, EveryRefiningModelMergesToThePaperModel) {
  const Scan scans[] = {FarScan(), FarScan({{80, 250}}), FarScan({{0, 700}, {160, 450}}),
                        FarScan({{26, 300}, {27, 310}}), FarScan({{79, 120}, {80, 580}})};
  std::mt19937_64 rng(11);
  std::normal_distribution<double> v(250.0, 80.0), w(0.0, 20.0), pos(2500.0, 1500.0), heading(0.0, 120.0);
  std::uniform_real_distribution<double> run_time(0.0, 150.0);
  for (const char* name : {"memory", "config", "mixture", "phase"}) {
    SCOPED_TRACE(name);
    const std::shared_ptr<const FeatureModelInterface> model = CreateFeatureModel(name);
    ASSERT_TRUE(model && model->Coarse());
    Learner fine(model), paper(std::make_shared<PaperFeatureModel>());
    for (int i = 0; i < 2000; ++i) {
      StepContext context;
      context.odometry = Pose2D{pos(rng), pos(rng) / 2.0, heading(rng)};
      if (i % 7 != 0) context.previous = Velocities{v(rng), w(rng)};
      context.run_time_s = run_time(rng);
      const Scan& scan = scans[rng() % 5];
      const double tv = v(rng), tw = w(rng);
      ASSERT_TRUE(fine.Add(scan, context, tv, tw));
      ASSERT_TRUE(paper.Add(scan, tv, tw));
    }
    const CellTable merged = CoarseTable(*model, fine.table());
    ASSERT_EQ(merged.CellCount(), PaperFeatureModel::kCells);
    for (int c = 0; c < PaperFeatureModel::kCells; ++c) {
      const CellStats& a = merged.At(c);
      const CellStats& b = paper.table().At(c);
      ASSERT_EQ(a.translation_mm_s.n(), b.translation_mm_s.n()) << c;
      if (b.translation_mm_s.n() == 0) continue;
      EXPECT_NEAR(a.translation_mm_s.mean(), b.translation_mm_s.mean(), 1e-9) << c;
      EXPECT_NEAR(a.rotation_deg_s.mean(), b.rotation_deg_s.mean(), 1e-9) << c;
      EXPECT_NEAR(a.translation_mm_s.m2(), b.translation_mm_s.m2(), 1e-9 * b.translation_mm_s.m2()) << c;
      EXPECT_NEAR(a.rotation_deg_s.m2(), b.rotation_deg_s.m2(), 1e-9 * b.rotation_deg_s.m2()) << c;
    }
  }
}

}  // namespace
}  // namespace bayes_imitation
