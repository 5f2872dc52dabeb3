// CellTable: per-cell accumulators, bounds, merge.
#include "bayes_imitation/core/learning/cell_table.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace {

TEST(CellTableTest, AddGoesToItsCell) {
  CellTable table(180);
  EXPECT_EQ(table.CellCount(), 180);
  EXPECT_EQ(table.SeenCells(), 0);
  table.Add(75, 100.0, -10.0);
  table.Add(75, 300.0, 10.0);
  table.Add(0, 50.0, 5.0);
  EXPECT_EQ(table.SeenCells(), 2);
  const CellStats& stats = table.At(75);
  EXPECT_EQ(stats.translation_mm_s.n(), 2);
  EXPECT_DOUBLE_EQ(stats.translation_mm_s.mean(), 200.0);
  EXPECT_DOUBLE_EQ(stats.translation_mm_s.Variance(), 10000.0);  // MLE: (100^2 + 100^2) / 2
  EXPECT_DOUBLE_EQ(stats.rotation_deg_s.mean(), 0.0);
  EXPECT_DOUBLE_EQ(stats.rotation_deg_s.Variance(), 100.0);
  EXPECT_EQ(table.At(1).translation_mm_s.n(), 0);
}

TEST(CellTableTest, OutOfRangeThrows) {
  CellTable table(180);
  EXPECT_THROW(table.Add(180, 0, 0), std::out_of_range);
  EXPECT_THROW(table.Add(-1, 0, 0), std::out_of_range);
  EXPECT_THROW(table.At(180), std::out_of_range);
  EXPECT_THROW(table.Mutable(-1), std::out_of_range);
  EXPECT_THROW(CellTable(-1), std::invalid_argument);
  EXPECT_EQ(CellTable(0).CellCount(), 0);
}

TEST(CellTableTest, MergeCellByCell) {
  CellTable a(4), b(4);
  a.Add(1, 1.0, 10.0);
  b.Add(1, 3.0, 30.0);
  b.Add(3, 7.0, 70.0);
  a.Merge(b);
  EXPECT_EQ(a.SeenCells(), 2);
  EXPECT_EQ(a.At(1).translation_mm_s.n(), 2);
  EXPECT_DOUBLE_EQ(a.At(1).translation_mm_s.mean(), 2.0);
  EXPECT_DOUBLE_EQ(a.At(1).rotation_deg_s.m2(), 200.0);
  EXPECT_DOUBLE_EQ(a.At(3).rotation_deg_s.mean(), 70.0);
  EXPECT_THROW(a.Merge(CellTable(5)), std::invalid_argument);
}

TEST(CellTableTest, UnmergeUndoesMerge) {
  CellTable a(4), b(4);
  a.Add(1, 1.0, 10.0);
  a.Add(2, 5.0, -5.0);
  b.Add(1, 3.0, 30.0);
  b.Add(3, 7.0, 70.0);
  CellTable both = a;
  both.Merge(b);
  both.Unmerge(b);
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(both.At(c).translation_mm_s.n(), a.At(c).translation_mm_s.n()) << c;
    EXPECT_DOUBLE_EQ(both.At(c).translation_mm_s.mean(), a.At(c).translation_mm_s.mean());
    EXPECT_DOUBLE_EQ(both.At(c).rotation_deg_s.mean(), a.At(c).rotation_deg_s.mean());
    EXPECT_EQ(both.At(c).rotation_deg_s.m2(), 0.0);  // one sample left per cell
  }
  EXPECT_EQ(both.SeenCells(), 2);
  // b has a sample in cell 3 that a has not: refused, a unchanged.
  EXPECT_THROW(a.Unmerge(b), std::invalid_argument);
  EXPECT_EQ(a.At(1).translation_mm_s.n(), 1);
  EXPECT_THROW(a.Unmerge(CellTable(5)), std::invalid_argument);
}

}  // namespace
}  // namespace bayes_imitation
