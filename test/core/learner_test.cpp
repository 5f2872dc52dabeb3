// Learner: samples go to the scan's cell; scans without a cell are counted.
#include "bayes_imitation/core/learning/learner.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/paper_feature_model.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::SectorModel;

TEST(LearnerTest, SamplesGoToTheScansCell) {
  Learner learner(std::make_shared<PaperFeatureModel>());
  EXPECT_EQ(learner.table().CellCount(), 180);
  EXPECT_TRUE(learner.Add(FarScan({{80, 250}}), 200.0, 0.0));   // cell 75
  EXPECT_TRUE(learner.Add(FarScan({{80, 260}}), 100.0, 20.0));  // cell 75
  EXPECT_TRUE(learner.Add(FarScan(), 500.0, -3.0));             // cell 150
  EXPECT_EQ(learner.added(), 3);
  EXPECT_EQ(learner.skipped_no_cell(), 0);
  EXPECT_EQ(learner.table().SeenCells(), 2);
  const CellStats& c75 = learner.table().At(75);
  EXPECT_EQ(c75.translation_mm_s.n(), 2);
  EXPECT_DOUBLE_EQ(c75.translation_mm_s.mean(), 150.0);
  EXPECT_DOUBLE_EQ(c75.translation_mm_s.Variance(), 2500.0);
  EXPECT_DOUBLE_EQ(c75.rotation_deg_s.mean(), 10.0);
  EXPECT_DOUBLE_EQ(learner.table().At(150).translation_mm_s.mean(), 500.0);
}

TEST(LearnerTest, ScanWithoutCellIsSkippedAndCounted) {
  Learner learner(std::make_shared<PaperFeatureModel>());
  Scan bad;
  bad.ranges_mm.fill(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(learner.Add(bad, 100.0, 1.0));
  EXPECT_EQ(learner.added(), 0);
  EXPECT_EQ(learner.skipped_no_cell(), 1);
  EXPECT_EQ(learner.table().SeenCells(), 0);
}

TEST(LearnerTest, RejectsNonFiniteVelocitiesAndNullModel) {
  Learner learner(std::make_shared<PaperFeatureModel>());
  EXPECT_THROW(learner.Add(FarScan(), std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(learner.Add(FarScan(), 0.0, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  EXPECT_EQ(learner.table().SeenCells(), 0);
  EXPECT_THROW(Learner(nullptr), std::invalid_argument);
}

TEST(LearnerTest, WorksWithAnotherCellCount) {
  Learner learner(std::make_shared<SectorModel>());
  EXPECT_EQ(learner.table().CellCount(), 7);
  EXPECT_TRUE(learner.Add(FarScan({{160, 300}}), 10.0, 1.0));  // beam 160 -> sector 6
  EXPECT_TRUE(learner.Add(FarScan({{0, 300}}), 20.0, 2.0));    // beam 0 -> sector 0
  EXPECT_EQ(learner.table().At(6).translation_mm_s.n(), 1);
  EXPECT_EQ(learner.table().At(0).translation_mm_s.mean(), 20.0);
}

}  // namespace
}  // namespace bayes_imitation
