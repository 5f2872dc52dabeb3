// The phase model (docs/models.md, model "phase"): learning labels, and the
// PhaseTracker's forward algorithm against values computed by hand.
#include "bayes_imitation/core/features/phase_feature_model.h"

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/learning/welford.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;

constexpr int kK = PhaseFeatureModel::kPhases;
constexpr int kCells = PhaseFeatureModel::kCells;

// A scan whose paper cell is `paper_cell`: the first beam of cone a reads
// 100 D mm (D = 6: 600 mm), the first beam of cone b 10 mm more.
Scan ScanOfCell(int paper_cell, double time_s) {
  static const int kFirstBeam[6] = {0, 27, 54, 80, 107, 134};
  const int d = paper_cell / 30 + 1;
  int a = 0, b = 0;
  PaperFeatureModel::ConesOfAngle(paper_cell % 30, &a, &b);
  Scan scan = FarScan({{kFirstBeam[a], 100.0 * d}, {kFirstBeam[b], 100.0 * d + 10.0}});
  scan.time_s = time_s;
  return scan;
}

// 81 of 161 readings invalid: no paper cell.
Scan ScanWithoutCell(double time_s) {
  Scan scan = FarScan();
  for (int i = 0; i < 81; ++i) scan.ranges_mm[static_cast<size_t>(i)] = 5.0;
  scan.time_s = time_s;
  return scan;
}

void Teach(CellTable* table, int paper_cell, int phase, int n) {
  for (int i = 0; i < n; ++i) table->Add(PhaseFeatureModel::CellOf(paper_cell, phase), 100.0, 0.0);
}

// Phase k taught its own cell 3 k 30 times and the shared cell 150 (the far
// scan) 10 times: N_k = 40 for every k, so
//   e_k(3 k) = 30.5 / 130, e_j(3 k) = 0.5 / 130 for j != k (ratio 61),
//   e_k(150) = 10.5 / 130 for every k (an ambiguous cell).
CellTable RouteTable() {
  CellTable table(kCells);
  for (int k = 0; k < kK; ++k) {
    Teach(&table, 3 * k, k, 30);
    Teach(&table, 150, k, 10);
  }
  return table;
}

// b'' of the spec from the belief b and dt: the transition, then the jump mix.
PhaseTracker::Belief Predict(const PhaseTracker::Belief& b, double dt) {
  const double p = dt / 4.0;
  PhaseTracker::Belief out{};
  for (int k = 0; k < kK; ++k) {
    const double stay = (k == kK - 1) ? b[k] : (1.0 - p) * b[k];
    const double in = (k > 0) ? p * b[k - 1] : 0.0;
    out[k] = 0.99 * (stay + in) + 0.01 / kK;
  }
  return out;
}

TEST(PhaseFeatureModelTest, NameCellsCoarse) {
  const PhaseFeatureModel model;
  EXPECT_EQ(model.Name(), "phase");
  EXPECT_EQ(model.CellCount(), 5400);
  EXPECT_EQ(kK, 30);
  EXPECT_EQ(PhaseFeatureModel::kPhaseS, 4.0);
  EXPECT_EQ(model.Components(), 1);
  EXPECT_FALSE(model.NeedsOdometry());
  ASSERT_NE(model.Coarse(), nullptr);
  EXPECT_EQ(model.Coarse()->Name(), "paper");
  EXPECT_EQ(model.Coarse()->CellCount(), 180);
  EXPECT_EQ(model.CoarseCell(2279), 75);  // 30 * 75 + 29
  EXPECT_EQ(model.CoarseCell(2250), 75);
  EXPECT_EQ(model.CoarseCell(5399), 179);
  EXPECT_EQ(model.CoarseCell(0), 0);
}

// Learning: k = min(29, floor(t / 4)), negative times -> 0; cell = 30 P + k.
TEST(PhaseFeatureModelTest, LearningLabels) {
  const PhaseFeatureModel model;
  const Scan scan = FarScan({{80, 250}});  // paper cell 75 (features.md)
  const double times[] = {0.0, 3.99, 4.0, 119.0, 500.0, -1.0};
  const int phases[] = {0, 0, 1, 29, 29, 0};
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(times[i]);
    EXPECT_EQ(PhaseFeatureModel::PhaseOf(times[i]), phases[i]);
    StepContext context;
    context.run_time_s = times[i];
    ASSERT_TRUE(model.Cell(scan, context).has_value());
    EXPECT_EQ(*model.Cell(scan, context), 30 * 75 + phases[i]);
  }
  EXPECT_EQ(PhaseFeatureModel::PhaseOf(7.99), 1);
  EXPECT_EQ(PhaseFeatureModel::PhaseOf(8.0), 2);
  EXPECT_EQ(PhaseFeatureModel::PhaseOf(115.99), 28);
  EXPECT_EQ(PhaseFeatureModel::PhaseOf(116.0), 29);
  EXPECT_EQ(PhaseFeatureModel::PhaseOf(std::nan("")), 0);
  // The stateless form is the run's start.
  ASSERT_TRUE(model.Cell(scan).has_value());
  EXPECT_EQ(*model.Cell(scan), 2250);
  EXPECT_EQ(*model.Cell(FarScan()), 30 * 150);
  // Odometry and previous velocities play no part.
  StepContext other;
  other.run_time_s = 4.0;
  other.odometry = Pose2D{5000.0, 2000.0, 90.0};
  other.previous = Velocities{300.0, 20.0};
  EXPECT_EQ(*model.Cell(scan, other), 2251);
  EXPECT_FALSE(model.Cell(ScanWithoutCell(0.0)).has_value());
  EXPECT_FALSE(model.Cell(ScanWithoutCell(0.0), other).has_value());
}

TEST(PhaseFeatureModelTest, DescribeCell) {
  const PhaseFeatureModel model;
  // 2257 = 30 * 75 + 7; paper cell 75 is D=3 A=15 (cones 3,0); phase 7 is 28-32 s.
  EXPECT_EQ(model.DescribeCell(2257), "D=3 A=15 (cones 3,0) | phase 7 (t 28-32 s)");
  EXPECT_EQ(model.DescribeCell(0), "D=1 A=0 (cones 0,1) | phase 0 (t 0-4 s)");
  EXPECT_EQ(model.DescribeCell(29), "D=1 A=0 (cones 0,1) | phase 29 (t >= 116 s)");
  EXPECT_EQ(model.DescribeCell(5400), "invalid cell 5400");
  EXPECT_EQ(model.DescribeCell(-1), "invalid cell -1");
}

TEST(PhaseTrackerTest, ScanHelperGivesTheCell) {
  const PaperFeatureModel paper;
  for (int p = 0; p < 180; ++p) {
    ASSERT_EQ(paper.Cell(ScanOfCell(p, 0.0)), p) << p;
  }
}

TEST(PhaseTrackerTest, WrongTableSizeThrows) {
  EXPECT_THROW(PhaseTracker(CellTable(180)), std::invalid_argument);
  const PhaseFeatureModel model;
  EXPECT_THROW(model.NewTracker(CellTable(5401)), std::invalid_argument);
}

TEST(PhaseTrackerTest, StartsInPhaseZero) {
  const PhaseTracker tracker{CellTable(kCells)};
  EXPECT_EQ(tracker.belief()[0], 1.0);
  for (int k = 1; k < kK; ++k) EXPECT_EQ(tracker.belief()[k], 0.0);
  EXPECT_EQ(tracker.Phase(), 0);
  EXPECT_EQ(tracker.Describe(), "phase 0 (p 1.00)");
}

// Empty table: N_k = 0, e_k(P) = 0.5 / (0 + 180 * 0.5) = 1/180 for every k and P.
TEST(PhaseTrackerTest, EmptyTableGivesUniformEmissions) {
  const PhaseTracker tracker{CellTable(kCells)};
  for (int k = 0; k < kK; ++k) {
    for (int p = 0; p < 180; ++p) ASSERT_DOUBLE_EQ(tracker.Emission(k, p), 1.0 / 180.0);
  }
}

// Only two phases taught: phase 0 has n(150) = 3, n(75) = 1 (N_0 = 4), phase 1
// has n(75) = 4 (N_1 = 4), phases 2..29 nothing (N_k = 0).
//   e_0(75) = (1 + 0.5) / (4 + 90) = 3/188, e_1(75) = 4.5 / 94 = 9/188,
//   e_0(150) = 3.5 / 94, e_1(150) = 0.5 / 94, e_k(P) = 0.5 / 90 = 1/180 for k >= 2.
// First scan (dt = 0.1 s, L = 40): b' = (39/40, 1/40, 0, ...);
//   b'' = 0.99 b' + 0.01/30: (11587/12000, 301/12000, 1/3000 x 28).
//   u_0 = 11587/12000 * 3/188 = 11587/752000, u_1 = 301/12000 * 9/188 = 903/752000,
//   u_k = 1/3000 * 1/180 = 1/540000 (k >= 2);
//   sum = 12490/752000 + 28/540000; b = u / sum: b_0 = 0.924815, b_1 = 0.072073,
//   b_k = 0.000111 (k >= 2); argmax 0 -> cell 30 * 75 + 0 = 2250.
TEST(PhaseTrackerTest, OneForwardStepByHand) {
  CellTable table(kCells);
  Teach(&table, 150, 0, 3);
  Teach(&table, 75, 0, 1);
  Teach(&table, 75, 1, 4);
  PhaseTracker tracker(table);
  EXPECT_NEAR(tracker.Emission(0, 75), 3.0 / 188.0, 1e-15);
  EXPECT_NEAR(tracker.Emission(1, 75), 9.0 / 188.0, 1e-15);
  EXPECT_NEAR(tracker.Emission(0, 150), 3.5 / 94.0, 1e-15);
  EXPECT_NEAR(tracker.Emission(1, 150), 0.5 / 94.0, 1e-15);
  EXPECT_NEAR(tracker.Emission(0, 12), 0.5 / 94.0, 1e-15);
  EXPECT_NEAR(tracker.Emission(2, 75), 1.0 / 180.0, 1e-15);
  EXPECT_NEAR(tracker.Emission(29, 150), 1.0 / 180.0, 1e-15);

  const auto cell = tracker.Update(FarScan({{80, 250}}), StepContext{});  // P = 75, time 0
  ASSERT_TRUE(cell.has_value());
  EXPECT_EQ(*cell, 2250);
  const double sum = 12490.0 / 752000.0 + 28.0 / 540000.0;
  EXPECT_NEAR(tracker.belief()[0], 11587.0 / 752000.0 / sum, 1e-12);
  EXPECT_NEAR(tracker.belief()[1], 903.0 / 752000.0 / sum, 1e-12);
  for (int k = 2; k < kK; ++k) EXPECT_NEAR(tracker.belief()[k], 1.0 / 540000.0 / sum, 1e-12);
  // The same in lowest terms: 1564245/1691414, 121905/1691414, 94/845707.
  EXPECT_NEAR(tracker.belief()[0], 1564245.0 / 1691414.0, 1e-12);
  EXPECT_NEAR(tracker.belief()[1], 121905.0 / 1691414.0, 1e-12);
  EXPECT_NEAR(tracker.belief()[2], 94.0 / 845707.0, 1e-12);
  EXPECT_EQ(tracker.Phase(), 0);
  EXPECT_EQ(tracker.Describe(), "phase 0 (p 0.92)");

  // Second scan 0.2 s later, P = 75 again (p = 0.05): b'' from the belief above,
  // times e, normalised; phase 1 gains (0.2807) but phase 0 keeps it (0.7148).
  const PhaseTracker::Belief before = tracker.belief();
  Scan second = FarScan({{80, 250}});
  second.time_s = 0.2;
  EXPECT_EQ(tracker.Update(second, StepContext{}), 2250);
  const PhaseTracker::Belief predicted = Predict(before, 0.2);
  double s = 0.0;
  for (int k = 0; k < kK; ++k) s += predicted[k] * tracker.Emission(k, 75);
  for (int k = 0; k < kK; ++k) {
    EXPECT_NEAR(tracker.belief()[k], predicted[k] * tracker.Emission(k, 75) / s, 1e-12) << k;
  }
  EXPECT_NEAR(tracker.belief()[0], 0.7147528188309145, 1e-12);
  EXPECT_NEAR(tracker.belief()[1], 0.2806766025069174, 1e-12);
}

// An exact tie: phases 0 and 1 saw a million samples elsewhere, so
// e_0(150) = e_1(150) = 0.5 / (10^6 + 90) ~ 5e-7 and u_0 <= 0.966 * 5e-7 = 4.8e-7,
// while phases 2..29 (empty) all get u_k = 1/3000 * 1/180 = 1.85e-6, the same
// double: argmax is the smallest of them, phase 2.
TEST(PhaseTrackerTest, TiesGoToTheSmallerPhase) {
  CellTable table(kCells);
  table.Mutable(PhaseFeatureModel::CellOf(0, 0)).translation_mm_s = Welford::FromMoments(1000000, 100.0, 0.0);
  table.Mutable(PhaseFeatureModel::CellOf(3, 1)).translation_mm_s = Welford::FromMoments(1000000, 100.0, 0.0);
  PhaseTracker tracker(table);
  EXPECT_EQ(tracker.Update(FarScan(), StepContext{}), 30 * 150 + 2);
  EXPECT_EQ(tracker.Phase(), 2);
  for (int k = 3; k < kK; ++k) EXPECT_EQ(tracker.belief()[k], tracker.belief()[2]) << k;
  EXPECT_LT(tracker.belief()[0], tracker.belief()[2]);
}

// The same table through the model's NewTracker.
TEST(PhaseTrackerTest, NewTrackerIsAPhaseTracker) {
  CellTable table(kCells);
  Teach(&table, 75, 1, 4);
  const PhaseFeatureModel model;
  std::unique_ptr<CellTrackerInterface> tracker = model.NewTracker(table);
  ASSERT_NE(dynamic_cast<PhaseTracker*>(tracker.get()), nullptr);
  EXPECT_EQ(tracker->Describe(), "phase 0 (p 1.00)");
  // e_1(75) = 4.5/94 against e_0(75) = 0.5/90: u_1 / u_0 = (301 * 4.5/94) / (11587 / 180)
  // = 14.41 / 64.37 = 0.224: still phase 0.
  EXPECT_EQ(tracker->Update(FarScan({{80, 250}}), StepContext{}), 2250);
}

// Empty table, so b = b'' after each scan. First scan: b = (11587/12000,
// 301/12000, 1/3000, ...). Second scan with p = dt / 4:
//   b_0 = 0.99 (1 - p) 11587/12000 + 1/3000,
//   b_1 = 0.99 ((1 - p) 301/12000 + p 11587/12000) + 1/3000.
//   dt 0.1 (p 1/40):  b_0 = 44753407/48000000 = 0.93236265, b_1 = 1162637/24000000
//   dt 0.5 (p 1/8):   b_0 = 8032991/9600000 = 0.83676990,  b_1 = 679453/4800000
//   dt 2   (p 1/2):   b_0 = 1147913/2400000 = 0.47829708,  b_1 = 73607/150000
// dt outside (0, 2] (0, negative, 2.5 s) counts as 0.1 s.
TEST(PhaseTrackerTest, DtHandling) {
  struct Case {
    double first_s, second_s, b0, b1;
  };
  const double b0_01 = 44753407.0 / 48000000.0, b1_01 = 1162637.0 / 24000000.0;
  const Case cases[] = {
      {10.0, 10.1, b0_01, b1_01},
      {10.0, 10.5, 8032991.0 / 9600000.0, 679453.0 / 4800000.0},
      {10.0, 12.0, 1147913.0 / 2400000.0, 73607.0 / 150000.0},
      {10.0, 10.0, b0_01, b1_01},   // dt 0
      {10.0, 9.0, b0_01, b1_01},    // dt < 0 (clock reset)
      {10.0, 12.5, b0_01, b1_01},   // dt > 2 (a gap)
      {-3.0, 500.0, b0_01, b1_01},  // dt > 2
      {10.0, std::nan(""), b0_01, b1_01},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.second_s);
    PhaseTracker tracker{CellTable(kCells)};
    tracker.Update(ScanOfCell(40, c.first_s), StepContext{});
    // The first scan uses 0.1 s whatever its time.
    EXPECT_NEAR(tracker.belief()[0], 11587.0 / 12000.0, 1e-12);
    EXPECT_NEAR(tracker.belief()[1], 301.0 / 12000.0, 1e-12);
    EXPECT_NEAR(tracker.belief()[2], 1.0 / 3000.0, 1e-12);
    tracker.Update(ScanOfCell(41, c.second_s), StepContext{});
    EXPECT_NEAR(tracker.belief()[0], c.b0, 1e-12);
    EXPECT_NEAR(tracker.belief()[1], c.b1, 1e-12);
  }
}

// Empty table: uniform emissions, so the belief is b'' of the previous one at
// every scan whatever the cells; b_0 falls below b_1 at the 39th scan at
// 0.1 s (the jump drains b_0 as well: b_0 = 0.2589, b_1 = 0.2616 there).
TEST(PhaseTrackerTest, EmptyTableFollowsTransitionsOnly) {
  PhaseTracker tracker{CellTable(kCells)};
  PhaseTracker::Belief expected = tracker.belief();
  for (int i = 0; i < 60; ++i) {
    SCOPED_TRACE(i);
    expected = Predict(expected, 0.1);
    const int p = (i * 37) % 180;
    const std::optional<int> cell = tracker.Update(ScanOfCell(p, 0.1 * i), StepContext{});
    ASSERT_EQ(cell, 30 * p + tracker.Phase());
    for (int k = 0; k < kK; ++k) ASSERT_NEAR(tracker.belief()[k], expected[k], 1e-12) << k;
    EXPECT_EQ(tracker.Phase(), i + 1 < 39 ? 0 : 1);
  }
}

// A scan without a paper cell: nullopt, belief and clock untouched (the next
// scan's dt counts from the last scan with a cell).
TEST(PhaseTrackerTest, ScanWithoutCellLeavesBeliefUnchanged) {
  const CellTable table = RouteTable();
  PhaseTracker tracker(table);
  PhaseTracker reference(table);
  tracker.Update(ScanOfCell(0, 1.0), StepContext{});
  reference.Update(ScanOfCell(0, 1.0), StepContext{});
  const PhaseTracker::Belief before = tracker.belief();
  const std::string description = tracker.Describe();
  EXPECT_FALSE(tracker.Update(ScanWithoutCell(1.1), StepContext{}).has_value());
  EXPECT_FALSE(tracker.Update(ScanWithoutCell(1.2), StepContext{}).has_value());
  EXPECT_EQ(tracker.belief(), before);
  EXPECT_EQ(tracker.Describe(), description);
  // dt = 1.3 - 1.0 for both.
  tracker.Update(ScanOfCell(3, 1.3), StepContext{});
  reference.Update(ScanOfCell(3, 1.3), StepContext{});
  EXPECT_EQ(tracker.belief(), reference.belief());
  // A first scan without a cell: the next one is still the first (dt 0.1).
  PhaseTracker fresh{CellTable(kCells)};
  EXPECT_FALSE(fresh.Update(ScanWithoutCell(5.0), StepContext{}).has_value());
  EXPECT_EQ(fresh.belief()[0], 1.0);
  fresh.Update(ScanOfCell(3, 5.5), StepContext{});
  EXPECT_NEAR(fresh.belief()[0], 11587.0 / 12000.0, 1e-12);
}

// Scans of phase 0's cell keep phase 0; the first scan of phase 1's cell moves
// it: b''_1 >= 0.99 * b_0 / 40 + 1/3000 ~ 0.025 against b''_0 <= 0.97, and
// e_1 / e_0 = 61, so u_1 / u_0 ~ 61 * 0.025 / 0.97 ~ 1.6 > 1.
TEST(PhaseTrackerTest, MovesForwardOnTheNextPhasesCells) {
  PhaseTracker tracker(RouteTable());
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(tracker.Update(ScanOfCell(0, 0.1 * i), StepContext{}), 0);  // 30 * 0 + 0
  }
  EXPECT_EQ(tracker.Update(ScanOfCell(3, 1.0), StepContext{}), 30 * 3 + 1);
  EXPECT_GT(tracker.belief()[1], 0.6);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(tracker.Update(ScanOfCell(3, 1.1 + 0.1 * i), StepContext{}), 91);
  }
  EXPECT_GT(tracker.belief()[1], 0.99);
}

// The ambiguous cell 150 has e_k = 10.5 / 130 in every phase, so b = b'':
// the belief follows the transitions, and phase 1 keeps the argmax for 10
// scans (1 s; b_2 needs about T = 4 s of such scans to overtake b_1).
TEST(PhaseTrackerTest, StaysPutOnAmbiguousCells) {
  PhaseTracker tracker(RouteTable());
  double t = 0.0;
  for (int i = 0; i < 10; ++i, t += 0.1) tracker.Update(ScanOfCell(0, t), StepContext{});
  for (int i = 0; i < 5; ++i, t += 0.1) tracker.Update(ScanOfCell(3, t), StepContext{});
  ASSERT_EQ(tracker.Phase(), 1);
  for (int i = 0; i < 10; ++i, t += 0.1) {
    SCOPED_TRACE(i);
    const PhaseTracker::Belief expected = Predict(tracker.belief(), 0.1);
    EXPECT_EQ(tracker.Update(ScanOfCell(150, t), StepContext{}), 30 * 150 + 1);
    for (int k = 0; k < kK; ++k) EXPECT_NEAR(tracker.belief()[k], expected[k], 1e-12) << k;
  }
}

// Lift to phase 20: from phase 1, scans whose cell (60) only phase 20 was
// taught. Every other phase has e_j(60) = 0.5 / 130, phase 20 has 30.5 / 130
// (ratio 61). With x = b_20 before a scan: b''_20 >= y = 0.99 * 0.975 x + 1/3000
// and the posterior b_20 >= 61 y / (61 y + 1 - y) (both increasing in x).
// From x = 0: scan 1 -> x >= 61/3060 = 0.0199; scan 2 -> y >= 0.01957,
// x >= 0.549 > 1/2: argmax 20 from the 2nd scan on (bound 0.9857 at the 3rd).
TEST(PhaseTrackerTest, RelocalisesAfterALift) {
  PhaseTracker tracker(RouteTable());
  double t = 0.0;
  for (int i = 0; i < 10; ++i, t += 0.1) tracker.Update(ScanOfCell(0, t), StepContext{});
  for (int i = 0; i < 10; ++i, t += 0.1) tracker.Update(ScanOfCell(3, t), StepContext{});
  ASSERT_EQ(tracker.Phase(), 1);
  ASSERT_LT(tracker.belief()[20], 1e-3);
  tracker.Update(ScanOfCell(60, t), StepContext{});
  t += 0.1;
  EXPECT_GE(tracker.belief()[20], 61.0 / 3060.0 - 1e-12);
  EXPECT_LT(tracker.belief()[20], 0.5);
  EXPECT_NE(tracker.Phase(), 20);
  double bound = 61.0 / 3060.0;
  for (int i = 2; i <= 20; ++i, t += 0.1) {
    SCOPED_TRACE(i);
    const double y = 0.99 * 0.975 * bound + 1.0 / 3000.0;
    bound = 61.0 * y / (60.0 * y + 1.0);
    EXPECT_EQ(tracker.Update(ScanOfCell(60, t), StepContext{}), 30 * 60 + 20);
    EXPECT_GE(tracker.belief()[20], bound - 1e-12);
  }
  EXPECT_GT(tracker.belief()[20], 0.99);
}

// A run as it was taught (phase k's cell during [4 k, 4 k + 4) s at 10 Hz,
// then the last phase's cell on): argmax is the true phase at every scan,
// since the first scan of phase k + 1's cell already moves it (see above).
TEST(PhaseTrackerTest, FollowsATaughtRun) {
  PhaseTracker tracker(RouteTable());
  for (int i = 0; i < 1400; ++i) {
    const int phase = i / 40 < kK - 1 ? i / 40 : kK - 1;
    ASSERT_EQ(tracker.Update(ScanOfCell(3 * phase, 0.1 * i), StepContext{}), 30 * 3 * phase + phase)
        << "scan " << i;
  }
}

// Normalising every scan keeps long runs finite: 100000 scans (2.8 h at 10 Hz).
TEST(PhaseTrackerTest, LongRunStaysNormalised) {
  PhaseTracker tracker(RouteTable());
  for (int i = 0; i < 100000; ++i) {
    const int p = (i * 7919) % 180;
    ASSERT_TRUE(tracker.Update(ScanOfCell(p, 0.1 * i), StepContext{}).has_value());
  }
  double sum = 0.0;
  for (double b : tracker.belief()) {
    ASSERT_TRUE(std::isfinite(b));
    ASSERT_GE(b, 0.01 / kK * 0.5 / 130.0);  // never below b''_min * e_min
    sum += b;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

}  // namespace
}  // namespace bayes_imitation
