// Models cones, memory, config and mixture of docs/models.md: hand-computed
// cells, the bins' edges, the back-off to the paper's cell, descriptions.
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/cones_feature_model.h"
#include "bayes_imitation/core/features/config_feature_model.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/memory_feature_model.h"
#include "bayes_imitation/core/features/mixture_feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/step_context.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;

// The spec's r[80] = 250 example: paper D = 3, a = 3, b = 0, A = 15, P = 75.
Scan Ahead250() { return FarScan({{80, 250}}); }

// 81 of 161 readings invalid (80 valid): no paper cell, so no cell in any model.
Scan TooFewValid() {
  Scan scan = FarScan();
  for (int i = 0; i < 81; ++i) scan.ranges_mm[static_cast<size_t>(i)] = 5.0;
  return scan;
}

StepContext Previous(double rot_deg_s) {
  StepContext context;
  context.previous = Velocities{100.0, rot_deg_s};
  return context;
}

StepContext At(double x_mm, double y_mm, double theta_deg) {
  StepContext context;
  context.odometry = Pose2D{x_mm, y_mm, theta_deg};
  return context;
}

// ---------------------------------------------------------------- cones

TEST(ConesFeatureModelTest, NameCountNoCoarse) {
  const ConesFeatureModel model;
  EXPECT_EQ(model.Name(), "cones");
  EXPECT_EQ(model.CellCount(), 729);  // 3^6
  EXPECT_EQ(model.Coarse(), nullptr);
  EXPECT_EQ(model.Components(), 1);
  EXPECT_FALSE(model.NeedsOdometry());
}

TEST(ConesFeatureModelTest, Levels) {
  EXPECT_EQ(ConesFeatureModel::LevelOf(20), 0);
  EXPECT_EQ(ConesFeatureModel::LevelOf(499.9), 0);
  EXPECT_EQ(ConesFeatureModel::LevelOf(500), 1);
  EXPECT_EQ(ConesFeatureModel::LevelOf(999.9), 1);
  EXPECT_EQ(ConesFeatureModel::LevelOf(1000), 2);
  EXPECT_EQ(ConesFeatureModel::LevelOf(3995), 2);
}

TEST(ConesFeatureModelTest, HandComputedCells) {
  const ConesFeatureModel model;
  // Nothing near: every cone 3995, level 2: 2 (1 + 3 + 9 + 27 + 81 + 243) = 728.
  EXPECT_EQ(model.Cell(FarScan()), 728);
  // r[80] = 250 in cone 3 (beams 80..106): level 0 there, 728 - 2 * 27 = 674.
  EXPECT_EQ(model.Cell(Ahead250()), 674);
  // Beam 10 (cone 0) 300 -> 0, beam 40 (cone 1) 700 -> 1, beam 60 (cone 2)
  // 999.9 -> 1, beam 90 (cone 3) 1000 -> 2, beam 120 (cone 4) 450 -> 0, cone 5
  // 3995 -> 2: 0 + 1*3 + 1*9 + 2*27 + 0*81 + 2*243 = 3 + 9 + 54 + 486 = 552.
  const Scan mixed = FarScan({{10, 300}, {40, 700}, {60, 999.9}, {90, 1000}, {120, 450}});
  EXPECT_EQ(model.Cell(mixed), 552);
  // Cone edges: beam 26 is cone 0, beam 27 cone 1, beam 160 cone 5. 499.9 in
  // cone 0 -> 0, 500 in cone 1 -> 1, 20 in cone 5 -> 0, the rest 2:
  // 0 + 1*3 + 2*9 + 2*27 + 2*81 + 0*243 = 3 + 18 + 54 + 162 = 237.
  EXPECT_EQ(model.Cell(FarScan({{26, 499.9}, {27, 500}, {160, 20}})), 237);
  // An invalid reading (10 mm) is ignored: the all-far cell 728. Two readings
  // in one cone: the minimum counts (cone 2: min(800, 400) = 400 -> 0):
  // 728 - 2 * 9 = 710.
  EXPECT_EQ(model.Cell(FarScan({{50, 10}})), 728);
  EXPECT_EQ(model.Cell(FarScan({{60, 800}, {70, 400}})), 710);
  // The context does not matter.
  EXPECT_EQ(model.Cell(mixed, Previous(20.0)), 552);
  EXPECT_EQ(model.Cell(mixed, At(1500, 500, 0)), 552);
}

// The spec's paper examples as cones cells.
TEST(ConesFeatureModelTest, PaperExamples) {
  const ConesFeatureModel model;
  // r[0] = 700 (cone 0 -> 1), r[160] = 450 (cone 5 -> 0), the rest 2:
  // 1 + 2 (3 + 9 + 27 + 81) + 0 * 243 = 1 + 240 = 241 (paper cell 145).
  EXPECT_EQ(model.Cell(FarScan({{0, 700}, {160, 450}})), 241);
  // r[26] = 300, r[27] = 310: cones 0 and 1 -> 0, the rest 2:
  // 2 (9 + 27 + 81 + 243) = 720 (paper cell 60).
  EXPECT_EQ(model.Cell(FarScan({{26, 300}, {27, 310}})), 720);
}

// Why cones has no coarse model: one cones cell holds scans of two paper
// cells, and one paper cell scans of two cones cells.
TEST(ConesFeatureModelTest, DoesNotDetermineThePaperCell) {
  const ConesFeatureModel cones;
  const PaperFeatureModel paper;
  // r[80] = 250 and 450: both cone 3 level 0 (674); paper D = 3 (75) and
  // D = lround(4.5) = 5 (30 * 4 + 15 = 135).
  EXPECT_EQ(cones.Cell(FarScan({{80, 250}})), 674);
  EXPECT_EQ(cones.Cell(FarScan({{80, 450}})), 674);
  EXPECT_EQ(paper.Cell(FarScan({{80, 250}})), 75);
  EXPECT_EQ(paper.Cell(FarScan({{80, 450}})), 135);
  // Nothing near and r[0] = 700: both paper 150 (D clipped to 6, a = 0,
  // b = 1); cones 728 and 728 - 1 = 727 (cone 0 level 1).
  EXPECT_EQ(paper.Cell(FarScan({{0, 700}})), 150);
  EXPECT_EQ(cones.Cell(FarScan({{0, 700}})), 727);
  EXPECT_EQ(cones.Cell(FarScan()), 728);
}

TEST(ConesFeatureModelTest, DescribeCell) {
  const ConesFeatureModel model;
  // 552 in base 3, digit k = cone k: 552 = 0 + 1*3 + 1*9 + 2*27 + 0*81 + 2*243.
  EXPECT_EQ(model.DescribeCell(552), "cones R->L 0 1 1 2 0 2 (<500/500-1000/>=1000 mm)");
  EXPECT_NE(model.DescribeCell(0).find("cones R->L 0 0 0 0 0 0"), std::string::npos);
  EXPECT_NE(model.DescribeCell(728).find("cones R->L 2 2 2 2 2 2"), std::string::npos);
  EXPECT_NE(model.DescribeCell(729).find("invalid"), std::string::npos);
  EXPECT_NE(model.DescribeCell(-1).find("invalid"), std::string::npos);
}

// ---------------------------------------------------------------- memory

TEST(MemoryFeatureModelTest, RotationBinEdges) {
  EXPECT_EQ(MemoryFeatureModel::RotationBin(-10.0), 0);
  EXPECT_EQ(MemoryFeatureModel::RotationBin(-5.01), 0);
  EXPECT_EQ(MemoryFeatureModel::RotationBin(-5.0), 1);
  EXPECT_EQ(MemoryFeatureModel::RotationBin(0.0), 1);
  EXPECT_EQ(MemoryFeatureModel::RotationBin(5.0), 1);
  EXPECT_EQ(MemoryFeatureModel::RotationBin(5.01), 2);
  EXPECT_STREQ(MemoryFeatureModel::RotationBinName(0), "right");
  EXPECT_STREQ(MemoryFeatureModel::RotationBinName(1), "straight");
  EXPECT_STREQ(MemoryFeatureModel::RotationBinName(2), "left");
}

TEST(MemoryFeatureModelTest, NameCountCoarse) {
  const MemoryFeatureModel model;
  EXPECT_EQ(model.Name(), "memory");
  EXPECT_EQ(model.CellCount(), 540);  // 180 * 3
  ASSERT_NE(model.Coarse(), nullptr);
  EXPECT_EQ(model.Coarse()->Name(), "paper");
  EXPECT_EQ(model.Coarse()->CellCount(), 180);
  EXPECT_EQ(model.Components(), 1);
  EXPECT_FALSE(model.NeedsOdometry());
}

TEST(MemoryFeatureModelTest, HandComputedCells) {
  const MemoryFeatureModel model;
  // P = 75 (r[80] = 250): 3 * 75 = 225 plus rb.
  const Scan scan = Ahead250();
  EXPECT_EQ(model.Cell(scan, Previous(-10.0)), 225);  // right
  EXPECT_EQ(model.Cell(scan, Previous(-5.0)), 226);   // the band's end: straight
  EXPECT_EQ(model.Cell(scan, Previous(0.0)), 226);
  EXPECT_EQ(model.Cell(scan, Previous(5.0)), 226);
  EXPECT_EQ(model.Cell(scan, Previous(5.01)), 227);   // left
  EXPECT_EQ(model.Cell(scan, StepContext{}), 226);    // no previous step: straight
  EXPECT_EQ(model.Cell(scan), 226);                   // stateless form: straight
  // Nothing near: P = 150, 3 * 150 + 2 = 452 after a left turn; the odometry
  // and run time do not matter.
  StepContext context = Previous(12.0);
  context.odometry = Pose2D{5000, 2000, 90};
  context.run_time_s = 30.0;
  EXPECT_EQ(model.Cell(FarScan(), context), 452);
  EXPECT_EQ(model.CoarseCell(225), 75);
  EXPECT_EQ(model.CoarseCell(227), 75);
  EXPECT_EQ(model.CoarseCell(228), 76);
  EXPECT_EQ(model.CoarseCell(539), 179);
}

TEST(MemoryFeatureModelTest, DescribeCell) {
  const MemoryFeatureModel model;
  EXPECT_EQ(model.DescribeCell(227), "D=3 A=15 (cones 3,0) | previous: left");
  EXPECT_EQ(model.DescribeCell(225), "D=3 A=15 (cones 3,0) | previous: right");
  EXPECT_EQ(model.DescribeCell(451), "D=6 A=0 (cones 0,1) | previous: straight");
  EXPECT_NE(model.DescribeCell(540).find("invalid"), std::string::npos);
}

// ---------------------------------------------------------------- config

TEST(ConfigFeatureModelTest, NameCountCoarse) {
  const ConfigFeatureModel model;
  EXPECT_EQ(model.Name(), "config");
  EXPECT_EQ(model.CellCount(), 23040);  // 180 * 128
  EXPECT_TRUE(model.NeedsOdometry());
  ASSERT_NE(model.Coarse(), nullptr);
  EXPECT_EQ(model.Coarse()->Name(), "paper");
  EXPECT_EQ(model.CoarseCell(9619), 75);   // 9619 = 128 * 75 + 19
  EXPECT_EQ(model.CoarseCell(23039), 179);
  EXPECT_EQ(model.CoarseCell(127), 0);
  EXPECT_EQ(model.CoarseCell(128), 1);
}

// pose = 16 xb + 4 yb + hb.
TEST(ConfigFeatureModelTest, PoseBinEdges) {
  auto x_bin = [](double x) { return *ConfigFeatureModel::PoseBin({x, 0, 0}) / 16; };
  EXPECT_EQ(x_bin(999.9), 0);
  EXPECT_EQ(x_bin(1000), 1);
  EXPECT_EQ(x_bin(-5), 0);      // clamped
  EXPECT_EQ(x_bin(7999.9), 7);
  EXPECT_EQ(x_bin(9000), 7);    // clamped
  EXPECT_EQ(x_bin(1e300), 7);   // no int overflow
  auto y_bin = [](double y) { return *ConfigFeatureModel::PoseBin({0, y, 0}) / 4; };
  EXPECT_EQ(y_bin(-0.1), 0);    // floor(-0.0001) = -1, clamped
  EXPECT_EQ(y_bin(2999.9), 2);
  EXPECT_EQ(y_bin(3000), 3);
  EXPECT_EQ(y_bin(4000), 3);    // clamped
  auto heading = [](double theta) { return *ConfigFeatureModel::PoseBin({0, 0, theta}); };
  EXPECT_EQ(heading(0), 0);       // east
  EXPECT_EQ(heading(44.9), 0);    // lround(0.499) = 0
  EXPECT_EQ(heading(45), 1);      // lround(0.5) = 1: north
  EXPECT_EQ(heading(-44.9), 0);
  EXPECT_EQ(heading(-45), 3);     // lround(-0.5) = -1 -> 3: south
  EXPECT_EQ(heading(-90), 3);     // south
  EXPECT_EQ(heading(134.9), 1);
  EXPECT_EQ(heading(135), 2);     // lround(1.5) = 2: west
  EXPECT_EQ(heading(180), 2);     // west
  EXPECT_EQ(heading(-180), 2);    // lround(-2) = -2 -> 2: west
  EXPECT_EQ(heading(315), 0);     // lround(3.5) = 4 -> 0: east
  EXPECT_EQ(heading(765), 1);     // lround(8.5) = 9 -> 1: north
  EXPECT_EQ(heading(-270), 1);    // -3 -> 1: north
  // x = 1500, y = 500, theta = -90: 16 * 1 + 4 * 0 + 3 = 19.
  EXPECT_EQ(ConfigFeatureModel::PoseBin({1500, 500, -90}), 19);
  // x = 9000, y = 3500, theta = 180: 16 * 7 + 4 * 3 + 2 = 126.
  EXPECT_EQ(ConfigFeatureModel::PoseBin({9000, 3500, 180}), 126);
  EXPECT_EQ(ConfigFeatureModel::PoseBin({7500, 3999, 89}), 16 * 7 + 4 * 3 + 1);  // 125
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ConfigFeatureModel::PoseBin({nan, 0, 0}), std::nullopt);
  EXPECT_EQ(ConfigFeatureModel::PoseBin({0, std::numeric_limits<double>::infinity(), 0}), std::nullopt);
  EXPECT_EQ(ConfigFeatureModel::PoseBin({0, 0, nan}), std::nullopt);
}

TEST(ConfigFeatureModelTest, HandComputedCells) {
  const ConfigFeatureModel model;
  // P = 75, pose 19: 128 * 75 + 19 = 9600 + 19 = 9619.
  EXPECT_EQ(model.Cell(Ahead250(), At(1500, 500, -90)), 9619);
  // P = 150, pose 126: 128 * 150 + 126 = 19200 + 126 = 19326.
  EXPECT_EQ(model.Cell(FarScan(), At(9000, 3500, 180)), 19326);
  // P = 60 (r[26] = 300, r[27] = 310: D = 3, a = 0, b = 1, A = 0) at the
  // origin facing east, pose 0: 128 * 60 + 0 = 7680.
  EXPECT_EQ(model.Cell(FarScan({{26, 300}, {27, 310}}), At(0, 0, 0)), 7680);
  // No odometry: no cell, whatever else the context holds.
  EXPECT_EQ(model.Cell(Ahead250(), Previous(0.0)), std::nullopt);
  EXPECT_EQ(model.Cell(Ahead250(), StepContext{}), std::nullopt);
  EXPECT_EQ(model.Cell(Ahead250()), std::nullopt);
  // A non-finite pose: no cell.
  EXPECT_EQ(model.Cell(Ahead250(), At(std::numeric_limits<double>::quiet_NaN(), 0, 0)), std::nullopt);
}

TEST(ConfigFeatureModelTest, DescribeCell) {
  const ConfigFeatureModel model;
  EXPECT_EQ(model.DescribeCell(9619), "D=3 A=15 (cones 3,0) | pose x 1000-1999 mm, y 0-999 mm, heading south");
  EXPECT_EQ(model.DescribeCell(19326), "D=6 A=0 (cones 0,1) | pose x 7000+ mm, y 3000+ mm, heading west");
  // 7680 + 16 * 3 + 4 * 2 + 1 = 7737: x 3000-3999, y 2000-2999, north.
  EXPECT_EQ(model.DescribeCell(7737), "D=3 A=0 (cones 0,1) | pose x 3000-3999 mm, y 2000-2999 mm, heading north");
  EXPECT_NE(model.DescribeCell(23040).find("invalid"), std::string::npos);
}

// ---------------------------------------------------------------- mixture

TEST(MixtureFeatureModelTest, NameCountComponents) {
  const MixtureFeatureModel model;
  EXPECT_EQ(model.Name(), "mixture");
  EXPECT_EQ(model.CellCount(), 540);
  EXPECT_EQ(model.Components(), 3);
  EXPECT_FALSE(model.NeedsOdometry());
  ASSERT_NE(model.Coarse(), nullptr);
  EXPECT_EQ(model.Coarse()->Name(), "paper");
  EXPECT_EQ(model.Component({100, -5.01}), 0);
  EXPECT_EQ(model.Component({100, -5.0}), 1);
  EXPECT_EQ(model.Component({0, 0.0}), 1);
  EXPECT_EQ(model.Component({100, 5.0}), 1);
  EXPECT_EQ(model.Component({100, 5.01}), 2);
  EXPECT_EQ(model.Component({-200, -30.0}), 0);  // the translation does not matter
}

TEST(MixtureFeatureModelTest, CellIsTheGroupsFirst) {
  const MixtureFeatureModel model;
  // P = 75: 3 * 75 = 225, whatever the previous step was.
  EXPECT_EQ(model.Cell(Ahead250()), 225);
  EXPECT_EQ(model.Cell(Ahead250(), Previous(20.0)), 225);
  EXPECT_EQ(model.Cell(Ahead250(), Previous(-20.0)), 225);
  EXPECT_EQ(model.Cell(Ahead250(), At(1500, 500, 0)), 225);
  // P = 150: 450. A taught left turn goes to 450 + 2 = 452.
  EXPECT_EQ(model.Cell(FarScan()), 450);
  EXPECT_EQ(*model.Cell(FarScan()) + model.Component({100, 12.0}), 452);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(model.CoarseCell(225 + k), 75);
  EXPECT_EQ(model.CoarseCell(228), 76);
}

TEST(MixtureFeatureModelTest, DescribeCell) {
  const MixtureFeatureModel model;
  EXPECT_EQ(model.DescribeCell(227), "D=3 A=15 (cones 3,0) | component left");
  EXPECT_EQ(model.DescribeCell(225), "D=3 A=15 (cones 3,0) | component right");
  EXPECT_EQ(model.DescribeCell(451), "D=6 A=0 (cones 0,1) | component straight");
  EXPECT_NE(model.DescribeCell(-3).find("invalid"), std::string::npos);
}

// ---------------------------------------------------------------- all

// CoarseCell(Cell(scan, context)) is the paper's cell, for every refining
// model, scan and context; cones has no coarse model.
TEST(ExtendedModelsTest, CoarseCellRoundTrips) {
  const PaperFeatureModel paper;
  const std::vector<Scan> scans = {FarScan(), Ahead250(), FarScan({{0, 700}, {160, 450}}),
                                   FarScan({{79, 120}, {80, 580}}), FarScan({{120, 200}, {60, 200}})};
  std::vector<StepContext> contexts = {StepContext{}, Previous(-10), Previous(0), Previous(5.01)};
  for (StepContext c : {At(0, 0, 0), At(1500, 500, -90), At(9000, 3500, 180), At(-5, 2500, 45)}) {
    c.previous = Velocities{50, -7};
    contexts.push_back(c);
  }
  const std::vector<std::shared_ptr<FeatureModelInterface>> models = {
      std::make_shared<MemoryFeatureModel>(), std::make_shared<ConfigFeatureModel>(),
      std::make_shared<MixtureFeatureModel>()};
  for (const auto& model : models) {
    ASSERT_NE(model->Coarse(), nullptr);
    for (size_t s = 0; s < scans.size(); ++s) {
      for (size_t c = 0; c < contexts.size(); ++c) {
        SCOPED_TRACE(model->Name() + " scan " + std::to_string(s) + " context " + std::to_string(c));
        const std::optional<int> cell = model->Cell(scans[s], contexts[c]);
        if (model->NeedsOdometry() && !contexts[c].odometry) {
          EXPECT_EQ(cell, std::nullopt);
          continue;
        }
        ASSERT_TRUE(cell.has_value());
        ASSERT_GE(*cell, 0);
        ASSERT_LT(*cell, model->CellCount());
        EXPECT_EQ(model->CoarseCell(*cell), *paper.Cell(scans[s]));
        EXPECT_EQ(model->Coarse()->Cell(scans[s]), paper.Cell(scans[s]));
      }
    }
  }
}

// Every paper cell has exactly CellCount / 180 fine cells (3, 128, 3), and
// the coarse descriptions are the paper's.
TEST(ExtendedModelsTest, EveryPaperCellHasItsFineCells) {
  const PaperFeatureModel paper;
  const std::vector<std::pair<std::shared_ptr<FeatureModelInterface>, int>> models = {
      {std::make_shared<MemoryFeatureModel>(), 3},
      {std::make_shared<ConfigFeatureModel>(), 128},
      {std::make_shared<MixtureFeatureModel>(), 3}};
  for (const auto& [model, per_paper_cell] : models) {
    SCOPED_TRACE(model->Name());
    std::vector<int> count(180, 0);
    for (int c = 0; c < model->CellCount(); ++c) {
      const int coarse = model->CoarseCell(c);
      ASSERT_GE(coarse, 0);
      ASSERT_LT(coarse, 180);
      ++count[static_cast<size_t>(coarse)];
      if (c % 97 == 0) {
        EXPECT_EQ(model->DescribeCell(c).rfind(paper.DescribeCell(coarse) + " | ", 0), 0u) << c;
      }
    }
    for (int p = 0; p < 180; ++p) EXPECT_EQ(count[static_cast<size_t>(p)], per_paper_cell) << p;
  }
}

TEST(ExtendedModelsTest, TooFewValidReadingsHaveNoCell) {
  const Scan scan = TooFewValid();
  StepContext full = Previous(10.0);
  full.odometry = Pose2D{1500, 500, 0};
  const std::vector<std::shared_ptr<FeatureModelInterface>> models = {
      std::make_shared<ConesFeatureModel>(), std::make_shared<MemoryFeatureModel>(),
      std::make_shared<ConfigFeatureModel>(), std::make_shared<MixtureFeatureModel>()};
  for (const auto& model : models) {
    SCOPED_TRACE(model->Name());
    EXPECT_EQ(model->Cell(scan), std::nullopt);
    EXPECT_EQ(model->Cell(scan, full), std::nullopt);
    EXPECT_EQ(model->Cell(scan, StepContext{}), std::nullopt);
  }
  // One more valid reading (81 of 161) gives cells again.
  Scan ok = scan;
  ok.ranges_mm[0] = 3995.0;
  EXPECT_EQ(ConesFeatureModel().Cell(ok), 728);
  EXPECT_EQ(MemoryFeatureModel().Cell(ok, full), 3 * 150 + 2);
  EXPECT_EQ(ConfigFeatureModel().Cell(ok, full), 128 * 150 + 16);
  EXPECT_EQ(MixtureFeatureModel().Cell(ok, full), 450);
}

// None of the four has a hidden state: the interface's default tracker gives
// Cell(scan, context) step by step (memory: 3 * 75 + 0 after a right turn).
TEST(ExtendedModelsTest, DefaultTrackerUsesTheContext) {
  const MemoryFeatureModel memory;
  const CellTable table(memory.CellCount());
  const std::unique_ptr<CellTrackerInterface> tracker = memory.NewTracker(table);
  EXPECT_EQ(tracker->Update(Ahead250(), Previous(-10.0)), 225);
  EXPECT_EQ(tracker->Update(Ahead250(), StepContext{}), 226);
  const ConfigFeatureModel config;
  const CellTable config_table(config.CellCount());
  EXPECT_EQ(config.NewTracker(config_table)->Update(Ahead250(), At(1500, 500, -90)), 9619);
}

}  // namespace
}  // namespace bayes_imitation
