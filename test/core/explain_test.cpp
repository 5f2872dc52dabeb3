// Explain: who taught a cell, with shares and time ranges, on a crafted model.
#include "bayes_imitation/core/explain/explain.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::MakeRecord;
using testing_util::VectorSource;

// Session 1 ("drive.log"): cell 150 from 00:10 to 00:20 (segment 1), then
// cell 75 from 02:15 to 02:40 (segment 2, 8 samples, rotation +20).
// Session 2 ("fix.log"): cell 75 at 00:00-00:01 (2 samples, rotation -10).
Model CraftedModel() {
  const Scan far = FarScan(), front = FarScan({{80, 250}});  // cells 150 and 75
  std::vector<ScanLogRecord> drive;
  for (int i = 0; i <= 10; ++i) drive.push_back(MakeRecord(1 + i, 10.0 + i, far, 300, 0));
  for (int i = 0; i < 8; ++i) {
    drive.push_back(MakeRecord(100 + i, 135.0 + (i == 7 ? 25.0 : 0.5 * i), front, 200, 20));
  }
  const std::vector<ScanLogRecord> fix = {MakeRecord(1, 0.0, front, 100, -10),
                                          MakeRecord(2, 1.0, front, 100, -10)};
  Model model = Model::Named("paper");
  model.has_provenance = true;
  const PaperFeatureModel paper;
  VectorSource a("drive.log", drive), b("fix.log", fix);
  SegmentOptions gap;
  gap.gap_s = 30.0;  // the 25 s step inside segment 2 is not a new segment
  LearnSession(&a, &model, gap);
  LearnSession(&b, &model, gap);
  return model;
}

TEST(ExplainTest, TeachersOfACellLargestShareFirst) {
  const Model model = CraftedModel();
  ASSERT_EQ(model.inputs[0].segments.size(), 2u);
  const std::vector<CellTeacher> teachers = TeachersOf(model, 75);
  ASSERT_EQ(teachers.size(), 2u);
  EXPECT_EQ(teachers[0].session, 1);
  EXPECT_EQ(teachers[0].segment, 2);
  EXPECT_EQ(teachers[0].path, "drive.log");
  EXPECT_DOUBLE_EQ(teachers[0].share, 0.8);
  EXPECT_EQ(teachers[0].start_s, 135.0);
  EXPECT_EQ(teachers[0].end_s, 160.0);
  EXPECT_EQ(teachers[0].first_scan_id, 100);
  EXPECT_EQ(teachers[0].last_scan_id, 107);
  EXPECT_DOUBLE_EQ(teachers[0].stats.rotation_deg_s.mean(), 20.0);
  EXPECT_EQ(teachers[1].session, 2);
  EXPECT_DOUBLE_EQ(teachers[1].share, 0.2);
  EXPECT_EQ(TeacherId(model, teachers[0]), "1.2");  // session of two segments
  EXPECT_EQ(TeacherId(model, teachers[1]), "2");    // session of one
  EXPECT_TRUE(TeachersOf(model, 0).empty());
}

TEST(ExplainTest, OneLineSummaryForRviz) {
  const Model model = CraftedModel();
  EXPECT_EQ(TaughtBySummary(model, 75),
            "taught by session 1.2 at 02:15-02:40 (80%), session 2 at 00:00-00:01 (20%)");
  EXPECT_EQ(TaughtBySummary(model, 75, 1), "taught by session 1.2 at 02:15-02:40 (80%), +1 more");
  EXPECT_EQ(TaughtBySummary(model, 150), "taught by session 1.1 at 00:10-00:20 (100%)");
  EXPECT_EQ(TaughtBySummary(model, 3), "not taught (unseen cell)");
  const std::vector<std::string> all = TaughtBySummaries(model);
  ASSERT_EQ(all.size(), 180u);
  EXPECT_EQ(all[75], TaughtBySummary(model, 75));
  Model old = Model::Named("paper");
  old.table.Add(75, 1.0, 2.0);
  EXPECT_EQ(TaughtBySummary(old, 75), "taught by: unknown (model without provenance)");
}

TEST(ExplainTest, ExplainCellListsStatisticsAndTeachers) {
  const Model model = CraftedModel();
  const PaperFeatureModel paper;
  const std::string text = ExplainCell(model, paper, 75);
  EXPECT_EQ(text.rfind("cell 75: D=3 A=15 (cones 3,0)\n", 0), 0u) << text;
  // n 10, translation (8 * 200 + 2 * 100) / 10 = 180, rotation (160 - 20) / 10 = 14.
  EXPECT_NE(text.find("n 10; translation 180.0 mm/s (sd 40.0); rotation 14.0 deg/s (sd 12.0)"),
            std::string::npos)
      << text;
  const size_t first = text.find("session 1.2");
  const size_t second = text.find("session 2 ");
  ASSERT_NE(first, std::string::npos) << text;
  ASSERT_NE(second, std::string::npos) << text;
  EXPECT_LT(first, second);
  EXPECT_NE(text.find("80%", first), std::string::npos);
  EXPECT_NE(text.find("02:15-02:40  scans 100..107  drive.log", first), std::string::npos) << text;
  EXPECT_NE(text.find("00:00-00:01  scans 1..2  fix.log", second), std::string::npos) << text;

  EXPECT_NE(ExplainCell(model, paper, 3).find("not taught"), std::string::npos);
  Model old = Model::Named("paper");
  old.table.Add(75, 1.0, 2.0);
  EXPECT_NE(ExplainCell(old, paper, 75).find("no provenance"), std::string::npos);
}

// What the running robot's node publishes per decision, one case per source.
TEST(ExplainTest, DecisionExplanations) {
  const DecisionExplainer explainer(CraftedModel());
  PolicyDecision d;
  d.source = PolicyDecision::Source::kCell;
  d.scan_cell = 150;
  d.used_cell = 150;
  EXPECT_EQ(explainer.Explain(d), "cell 150: taught by session 1.1 at 00:10-00:20 (100%)");
  d.source = PolicyDecision::Source::kNearestCell;
  d.scan_cell = 76;
  d.used_cell = 75;
  EXPECT_EQ(explainer.Explain(d),
            "cell 76 unseen, using cell 75: taught by session 1.2 at 02:15-02:40 (80%), "
            "session 2 at 00:00-00:01 (20%)");
  d.source = PolicyDecision::Source::kStopUnseenCell;
  d.used_cell.reset();
  EXPECT_EQ(explainer.Explain(d), "cell 76 unseen: stop, nothing taught it");
  d.source = PolicyDecision::Source::kStopNoCell;
  d.scan_cell.reset();
  EXPECT_EQ(explainer.Explain(d), "no cell (fewer than half the readings valid): stop");
  EXPECT_EQ(explainer.TaughtBy(75), TaughtBySummary(CraftedModel(), 75));
  EXPECT_EQ(explainer.TaughtBy(180), "");
  EXPECT_EQ(explainer.TaughtBy(-1), "");

  Model old = Model::Named("paper");
  old.table.Add(75, 1.0, 2.0);
  d.source = PolicyDecision::Source::kCell;
  d.scan_cell = d.used_cell = 75;
  EXPECT_EQ(DecisionExplainer(old).Explain(d),
            "cell 75: taught by: unknown (model without provenance)");
}

// The time shown is when the segment was in the cell, not the whole segment.
TEST(ExplainTest, TimeRangeIsWhenTheSegmentWasInTheCell) {
  const Scan far = FarScan(), front = FarScan({{80, 250}});  // cells 150 and 75
  // One segment 00:00-01:39 (a record a second); cell 75 from 00:40 to 00:49.
  std::vector<ScanLogRecord> drive;
  for (int i = 0; i < 100; ++i) {
    drive.push_back(MakeRecord(i + 1, i, i >= 40 && i < 50 ? front : far, 300, 0));
  }
  Model model = Model::Named("paper");
  model.has_provenance = true;
  VectorSource source("drive.log", drive);
  SegmentOptions gap;
  gap.gap_s = 2.0;
  LearnSession(&source, &model, gap);
  ASSERT_EQ(model.inputs[0].segments.size(), 1u);
  EXPECT_EQ(TaughtBySummary(model, 75), "taught by session 1 at 00:40-00:49 (100%)");
  EXPECT_EQ(TaughtBySummary(model, 150), "taught by session 1 at 00:00-01:39 (100%)");
  EXPECT_NE(ExplainCell(model, PaperFeatureModel(), 75).find("00:40-00:49  scans 41..50  drive.log"),
            std::string::npos)
      << ExplainCell(model, PaperFeatureModel(), 75);
}

TEST(ExplainTest, ClockFormat) {
  EXPECT_EQ(FormatClock(0.0), "00:00");
  EXPECT_EQ(FormatClock(59.99), "00:59");
  EXPECT_EQ(FormatClock(135.0), "02:15");
  EXPECT_EQ(FormatClock(3600.0 + 62.5), "1:01:02");
  EXPECT_EQ(FormatClock(-1.0), "00:00");
  EXPECT_EQ(FormatTimeRange(135.0, 160.0), "02:15-02:40");
  EXPECT_EQ(FormatTimeRange(15.1, 15.9), "00:15");
}

}  // namespace
}  // namespace bayes_imitation
