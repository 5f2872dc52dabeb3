// LearnFromSource: every record of a source into the learner, with provenance.
#include "bayes_imitation/core/learning/learn_from_source.h"

#include <memory>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::ReadText;
using testing_util::TempDir;
using testing_util::WriteText;

TEST(LearnFromSourceTest, CountsRecordsSkipsAndBytes) {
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
  Learner learner(std::make_shared<PaperFeatureModel>());
  int progress_calls = 0;
  const ModelInput input = LearnFromSource(&reader, &learner, [&](const RecordSourceInterface& s) {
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
  const Welford& v = learner.table().At(75).translation_mm_s;
  EXPECT_EQ(v.n(), 5000);
  EXPECT_DOUBLE_EQ(v.mean(), 200.0);
  EXPECT_DOUBLE_EQ(v.Variance(), 10000.0);  // half 100, half 300
}

}  // namespace
}  // namespace bayes_imitation
