// LearnSession: every record of a source into the model, with provenance.
#include "bayes_imitation/core/learning/learn_from_source.h"

#include <memory>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/learning/provenance.h"
#include "bayes_imitation/core/learning/session_learner.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using namespace testing_util;  // FarScan, TempDir, ReadText, ...

TEST(LearnSessionTest, CountsRecordsSkipsAndBytes) {
  TempDir dir;
  const std::string path = dir.File("run.log");
  {
    ScanLogWriter writer(path);
    ScanLogRecord r;
    for (int i = 0; i < 5000; ++i) {  // more than one progress period
      r.scan_id = i;
      r.scan = FarScan({{80, 250}});  // cell 75
      r.trans_mm_s = i % 2 ? 100.0 : 300.0;
      r.rot_deg_s = 1.0;
      writer.Write(r);
    }
    r.scan_id = 5000;
    r.scan.ranges_mm.fill(0.0);  // no cell
    writer.Write(r);
  }
  std::string text = ReadText(path);
  text += "scanIId: 5001\ntime: 1\n";  // a bad last record
  WriteText(path, text);

  ScanLogReader reader(path, ScanLogReaderOptions{true});
  Model model(std::make_shared<PaperFeatureModel>());
  int progress_calls = 0;
  const ModelInput input = LearnSession(&reader, &model, {}, [&](const RecordSourceInterface& s) {
    ++progress_calls;
    EXPECT_GT(s.BytesRead(), 0u);
    EXPECT_LE(s.BytesRead(), s.Bytes());
  });
  EXPECT_EQ(input.path, path);
  EXPECT_EQ(input.bytes, text.size());
  EXPECT_EQ(input.records, 5001);
  EXPECT_EQ(input.skipped_no_cell, 1);
  EXPECT_EQ(input.skipped_bad, 1);
  EXPECT_EQ(progress_calls, 5001 / kLearnProgressEvery);
  EXPECT_EQ(reader.BytesRead(), text.size());
  const Welford& v = model.table.At(75).translation_mm_s;
  EXPECT_EQ(v.n(), 5000);
  EXPECT_DOUBLE_EQ(v.mean(), 200.0);
  EXPECT_DOUBLE_EQ(v.Variance(), 10000.0);  // half 100, half 300
}

// The two ways of forming the totals: record order is plain Welford in the
// order the samples came (what a live table shows), the merged one the merge
// of the segments' contributions; both have the same segments and
// contributions and agree up to rounding.
TEST(SessionLearnerTest, RecordOrderTotalsAreTheSamplesInOrder) {
  std::vector<ScanLogRecord> records;
  Welford in_order;
  for (int i = 0; i < 30; ++i) {
    // Three runs (gaps of 5 s) of ten records, all in cell 75.
    const double t = (i / 10) * 10.0 + 0.1 * (i % 10);
    const double v = 100.0 + 37.0 * ((i * 7) % 11);
    records.push_back(testing_util::MakeRecord(i + 1, t, FarScan({{80, 250}}), v, 1.0));
    in_order.Add(v);
  }
  const Model empty(std::make_shared<PaperFeatureModel>());
  SessionLearner live(empty, "mem", SessionTotals::kRecordOrder);
  SessionLearner merged(empty, "mem", SessionTotals::kMergedContributions);
  LogContext context_a, context_b;
  for (const ScanLogRecord& r : records) {
    EXPECT_TRUE(live.Add(r, context_a.Next(r)));
    EXPECT_TRUE(merged.Add(r, context_b.Next(r)));
  }
  // The live table is there while learning, in record order.
  EXPECT_EQ(live.table().At(75).translation_mm_s.mean(), in_order.mean());
  EXPECT_EQ(live.table().At(75).translation_mm_s.m2(), in_order.m2());
  EXPECT_EQ(merged.table().At(75).translation_mm_s.n(), 0);  // the model before the session

  const Model a = live.Snapshot();
  const Model b = std::move(merged).Finish();
  EXPECT_EQ(CheckProvenance(a), "");
  EXPECT_EQ(CheckProvenance(b), "");
  ASSERT_EQ(a.inputs.size(), 1u);
  EXPECT_EQ(a.inputs[0].segments.size(), 3u);
  EXPECT_EQ(b.inputs[0].segments.size(), 3u);
  EXPECT_EQ(a.contributions.size(), 3u);  // one per segment in cell 75
  EXPECT_EQ(a.table.At(75).translation_mm_s.mean(), in_order.mean());
  EXPECT_EQ(a.table.At(75).translation_mm_s.m2(), in_order.m2());
  const Welford& m = b.table.At(75).translation_mm_s;
  EXPECT_EQ(m.n(), 30);
  EXPECT_NEAR(m.mean(), in_order.mean(), 1e-9);
  EXPECT_NEAR(m.m2(), in_order.m2(), 1e-6);
  // A snapshot leaves the learner going on.
  ScanLogRecord more = records.back();
  more.scan_id = 31;
  more.time_s += 0.1;
  EXPECT_TRUE(live.Add(more, StepContext()));
  EXPECT_EQ(live.Snapshot().inputs[0].records, 31);
}

}  // namespace
}  // namespace bayes_imitation
