// Model file: bit-exact round trip, atomic write, validation messages.
#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/io/model_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/config_feature_model.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/learning/provenance.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::ReadText;
using testing_util::TempDir;
using testing_util::WriteText;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

Model SampleModel() {
  Model model = Model::Named("paper");
  std::mt19937_64 rng(7);
  std::normal_distribution<double> v(300.0, 120.0), w(0.0, 30.0);
  for (int i = 0; i < 5000; ++i) {
    const int cell = static_cast<int>(rng() % 120);  // cells 120..179 stay unseen
    model.table.Add(cell, v(rng), w(rng));
  }
  // Awkward doubles: tiny, the largest M2 samples within the loader's
  // bounds can have (3 x 3600^2), subnormal, negative zero.
  model.table.Mutable(170).translation_mm_s = Welford::FromMoments(3, 0.1, 1.0 / 3.0);
  model.table.Mutable(170).rotation_deg_s = Welford::FromMoments(3, -1e-300, 3.0 * kMaxRecordRotationDegS * kMaxRecordRotationDegS);
  model.table.Mutable(171).translation_mm_s = Welford::FromMoments(1, -0.0, 0.0);
  model.table.Mutable(171).rotation_deg_s =
      Welford::FromMoments(1, std::numeric_limits<double>::denorm_min(), 0.0);
  model.inputs.push_back(testing_util::Input("/data/run 1.log", 123456789012ull, 5000, 17, 2));
  model.inputs.push_back(testing_util::Input("b.log", 0, 0, 0, 0));
  model.inputs.push_back(testing_util::Input("null", 1, 0, 0, 0));  // YAML keywords stay strings
  model.inputs.push_back(testing_util::Input("a: b # 'c' \"d\"", 2, 0, 0, 0));
  return model;
}

class ModelFileTest : public ::testing::Test {
 protected:
  // The saved sample model's text with line `line_prefix...` replaced by
  // `replacement`; returns the file path, sets *line to its 1-based line.
  std::string Edited(const std::string& line_prefix, const std::string& replacement,
                     int* line = nullptr) {
    const std::string path = dir_.File("edited.yaml");
    SaveModel(path, SampleModel());
    std::string text = ReadText(path);
    const size_t at = text.find(line_prefix);
    EXPECT_NE(at, std::string::npos) << line_prefix;
    const size_t end = text.find('\n', at);
    text.replace(at, end - at, replacement);
    if (line) *line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    WriteText(path, text);
    return path;
  }
  std::string LoadError(const std::string& path) {
    try {
      LoadModel(path);
    } catch (const ModelFileError& e) {
      return e.what();
    }
    return "";
  }
  TempDir dir_;
};

TEST_F(ModelFileTest, RoundTripIsBitExact) {
  const Model model = SampleModel();
  const std::string path = dir_.File("model.yaml");
  SaveModel(path, model);
  const Model loaded = LoadModel(path);
  EXPECT_EQ(loaded.feature_model_name(), "paper");
  ASSERT_EQ(loaded.table.CellCount(), 180);
  for (int c = 0; c < 180; ++c) {
    const CellStats& a = model.table.At(c);
    const CellStats& b = loaded.table.At(c);
    for (const auto& [x, y] : {std::make_pair(&a.translation_mm_s, &b.translation_mm_s),
                               std::make_pair(&a.rotation_deg_s, &b.rotation_deg_s)}) {
      EXPECT_EQ(x->n(), y->n()) << "cell " << c;
      EXPECT_TRUE(SameBits(x->mean(), y->mean())) << "cell " << c << " " << x->mean();
      EXPECT_TRUE(SameBits(x->m2(), y->m2())) << "cell " << c << " " << x->m2();
    }
  }
  ASSERT_EQ(loaded.inputs.size(), 4u);
  EXPECT_EQ(loaded.inputs[0].path, "/data/run 1.log");
  EXPECT_EQ(loaded.inputs[2].path, "null");
  EXPECT_EQ(loaded.inputs[3].path, "a: b # 'c' \"d\"");
  EXPECT_EQ(loaded.inputs[0].bytes, 123456789012ull);
  EXPECT_EQ(loaded.inputs[0].records, 5000);
  EXPECT_EQ(loaded.inputs[0].skipped_no_cell, 17);
  EXPECT_EQ(loaded.inputs[0].skipped_bad, 2);
  // Saving the loaded model gives the same text.
  const std::string again = dir_.File("again.yaml");
  SaveModel(again, loaded);
  EXPECT_EQ(ReadText(again), ReadText(path));
}

TEST_F(ModelFileTest, FileIsHumanReadable) {
  const std::string path = dir_.File("model.yaml");
  SaveModel(path, SampleModel());
  const std::string text = ReadText(path);
  for (const char* needle : {"format_version: 2", "name: paper", "cell_count: 180",
                             "translation: mm/s", "rotation: deg/s", "distance_clip_mm: 600",
                             "- {cell: 179, translation: {n: 0, mean: 0, m2: 0}",
                             "mean: 0.10000000000000001"}) {
    EXPECT_NE(text.find(needle), std::string::npos) << needle;
  }
}

// Models of more than 1024 cells (config: 23040) are written as version 3,
// with the seen cells only; loading gives the same table back.
TEST_F(ModelFileTest, LargeModelsListOnlyTheirSeenCells) {
  Model model = Model::Named("config");
  model.table.Add(7, 100.0, 1.0);
  model.table.Add(7, 300.0, -1.0);
  model.table.Add(19216, 0.1, 0.2);
  model.table.Add(23039, -50.0, 30.0);
  const std::string path = dir_.File("config.yaml");
  SaveModel(path, model);
  const std::string text = ReadText(path);
  EXPECT_NE(text.find("format_version: 3"), std::string::npos);
  size_t entries = 0;
  for (size_t at = text.find("- {cell: "); at != std::string::npos; at = text.find("- {cell: ", at + 1)) ++entries;
  EXPECT_EQ(entries, 3u);
  EXPECT_LT(text.size(), 2000u) << "a dense file would list 23040 cells";
  const Model loaded = LoadModel(path);
  ASSERT_EQ(loaded.table.CellCount(), ConfigFeatureModel::kCells);
  EXPECT_EQ(loaded.table.SeenCells(), 3);
  EXPECT_EQ(loaded.table.At(7).translation_mm_s.n(), 2);
  EXPECT_EQ(loaded.table.At(7).translation_mm_s.mean(), 200.0);
  EXPECT_EQ(loaded.table.At(7).translation_mm_s.m2(), 20000.0);
  EXPECT_EQ(loaded.table.At(19216).rotation_deg_s.mean(), 0.2);
  EXPECT_EQ(loaded.table.At(23039).translation_mm_s.mean(), -50.0);
  EXPECT_EQ(loaded.table.At(8).translation_mm_s.n(), 0);
  // Saving the loaded model gives the same text.
  const std::string again = dir_.File("again.yaml");
  SaveModel(again, loaded);
  EXPECT_EQ(ReadText(again), text);
  // A paper model (180 cells) stays version 2, every cell listed.
  SaveModel(path, SampleModel());
  EXPECT_NE(ReadText(path).find("format_version: 2"), std::string::npos);
}

TEST_F(ModelFileTest, Version3CellsMustAscendWithinTheModel) {
  Model model = Model::Named("config");
  model.table.Add(7, 100.0, 1.0);
  model.table.Add(9, 100.0, 1.0);
  const std::string path = dir_.File("config.yaml");
  SaveModel(path, model);
  const std::string text = ReadText(path);
  std::string swapped = text;
  swapped.replace(swapped.find("- {cell: 9,"), 11, "- {cell: 5,");
  WriteText(path, swapped);
  std::string error = LoadError(path);
  EXPECT_NE(error.find("cells[1].cell: is 5, cells must be listed in ascending order (after 7)"),
            std::string::npos)
      << error;
  std::string outside = text;
  outside.replace(outside.find("- {cell: 9,"), 11, "- {cell: 23040,");
  WriteText(path, outside);
  error = LoadError(path);
  EXPECT_NE(error.find("cells[1].cell: is 23040, outside 0..23039"), std::string::npos) << error;
}

TEST_F(ModelFileTest, WriteIsAtomic) {
  const std::string path = dir_.File("model.yaml");
  WriteText(path, "old content");
  SaveModel(path, SampleModel());
  EXPECT_NO_THROW(LoadModel(path));
  // Only the model is left in the directory: no temporary file.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
  // A failed save leaves the old file alone.
  EXPECT_THROW(SaveModel(dir_.File("no/such/dir/model.yaml"), SampleModel()), ModelFileError);
  Model wrong = Model::Named("paper");
  wrong.table = CellTable(7);
  EXPECT_THROW(SaveModel(path, wrong), ModelFileError);
  // A model of an unknown feature model cannot even be built, so never saved.
  EXPECT_THROW(Model::Named("nope"), UnknownFeatureModelError);
  EXPECT_NO_THROW(LoadModel(path));
}

TEST_F(ModelFileTest, ValidationNamesLineAndField) {
  struct Case {
    std::string prefix, replacement, field, message;
  } cases[] = {
      {"format_version:", "format_version: 5", "format_version", "unsupported version 5"},
      {"format_version:", "format_version: 0", "format_version", "this build reads 1..4"},
      {"format_version:", "format_version: x", "format_version", "not an integer"},
      {"  name: paper", "  name: fancy", "feature_model.name", "unknown feature model 'fancy'"},
      {"  cell_count:", "  cell_count: 179", "feature_model.cell_count", "179 cells"},
      {"    distance_clip_mm:", "    distance_clip_mm: 500",
       "feature_model.parameters.distance_clip_mm", "500, but this build's 'paper' model uses 600"},
      {"  translation: mm/s", "  translation: m/s", "units.translation", "expected 'mm/s'"},
      {"    records:", "    records: -1", "inputs[0].records", "must be >= 0"},
      {"  - {cell: 5,", "  - {cell: 6, translation: {n: 1, mean: 0, m2: 0}, rotation: {n: 1, mean: 0, m2: 0}}",
       "cells[5].cell", "is 6"},
      {"  - {cell: 7,", "  - {cell: 7, translation: {n: -1, mean: 0, m2: 0}, rotation: {n: 1, mean: 0, m2: 0}}",
       "cells[7].translation.n", "must be >= 0"},
      {"  - {cell: 8,", "  - {cell: 8, translation: {n: 2, mean: .nan, m2: 0}, rotation: {n: 2, mean: 0, m2: 0}}",
       "cells[8].translation.mean", "not a number"},
      {"  - {cell: 9,", "  - {cell: 9, translation: {n: 2, mean: 1e999, m2: 0}, rotation: {n: 2, mean: 0, m2: 0}}",
       "cells[9].translation.mean", "not a number"},
      {"  - {cell: 10,", "  - {cell: 10, translation: {n: 2, mean: 1, m2: -0.5}, rotation: {n: 2, mean: 0, m2: 0}}",
       "cells[10].translation.m2", "must be >= 0"},
      {"  - {cell: 11,", "  - {cell: 11, translation: {n: 2, mean: 1, m2: 0}, rotation: {n: 3, mean: 0, m2: 0}}",
       "cells[11]", "translation n and rotation n differ"},
      {"  - {cell: 175,", "  - {cell: 175, translation: {n: 0, mean: 4, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}",
       "cells[175].translation", "n is 0 but mean or m2 is not 0"},
      {"  - {cell: 12,", "  - {cell: 12, translation: {n: 2, mean: 1, m2: 0}, rotation: {n: 2, mean: 0}}",
       "cells[12].rotation.m2", "missing"},
      {"  - {cell: 13,", "  - {cell: 13, translation: {n: 2, mean: 1, m2: 0, sd: 1}, rotation: {n: 2, mean: 0, m2: 0}}",
       "cells[13].translation.sd", "unknown key"},
      {"  - {cell: 14,", "  - {cell: 14, translation: {n: 2, mean: abc, m2: 0}, rotation: {n: 2, mean: 0, m2: 0}}",
       "cells[14].translation.mean", "not a number: 'abc'"},
      {"  - {cell: 179,", "", "cells", "179 entries, expected 180"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.replacement);
    int line = 0;
    const std::string path = Edited(c.prefix, c.replacement, &line);
    const std::string error = LoadError(path);
    if (c.field == "cells") {
      // The list's line is where "cells:" starts.
      EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error;
      EXPECT_NE(error.find(": cells: 179 entries, expected 180"), std::string::npos) << error;
      continue;
    }
    EXPECT_EQ(error.rfind(path + ":" + std::to_string(line) + ": " + c.field + ": ", 0), 0u)
        << error;
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
  }
}

TEST_F(ModelFileTest, MissingTopLevelKeyAndBadFiles) {
  std::string path = Edited("units:", "unitz:");
  EXPECT_NE(LoadError(path).find(": unitz: unknown key"), std::string::npos) << LoadError(path);
  path = dir_.File("nothing.yaml");
  EXPECT_EQ(LoadError(path), path + ":0: file: cannot open for reading: No such file or directory");
  // A directory named the file (yaml-cpp read it as nothing and leaked its buffer).
  EXPECT_EQ(LoadError(dir_.path()), dir_.path() + ":0: file: is a directory, not a file");
  WriteText(path, "");
  EXPECT_EQ(LoadError(path), path + ":1: document: empty model file");
  WriteText(path, "format_version: 1\nfeature_model: {name: paper\n");
  EXPECT_EQ(LoadError(path).rfind(path + ":", 0), 0u);
  EXPECT_NE(LoadError(path).find(": yaml: "), std::string::npos) << LoadError(path);
  WriteText(path, "format_version: 1\n");
  EXPECT_EQ(LoadError(path), path + ":1: feature_model: missing");
  WriteText(path, "- a\n- b\n");
  EXPECT_NE(LoadError(path).find(": document: expected a map"), std::string::npos);
}

// A model with two sessions, the first of two segments.
Model ProvenanceModel() {
  using testing_util::FarScan;
  using testing_util::MakeRecord;
  std::vector<ScanLogRecord> a, b;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> v(300.0, 120.0), w(0.0, 30.0);
  const Scan scans[] = {FarScan(), FarScan({{80, 250}}), FarScan({{0, 700}, {160, 450}})};
  for (int i = 0; i < 300; ++i) {
    a.push_back(MakeRecord(i, 0.1 * i + (i >= 200 ? 50.0 : 0.0), scans[rng() % 3], v(rng), w(rng)));
  }
  for (int i = 0; i < 100; ++i) b.push_back(MakeRecord(i, 0.1 / 3 * i, scans[rng() % 3], v(rng), w(rng)));
  Model model = Model::Named("paper");
  model.has_provenance = true;
  const PaperFeatureModel paper;
  testing_util::VectorSource sa("/data/a b.log", a), sb("true", b);
  LearnSession(&sa, &model);
  LearnSession(&sb, &model);
  return model;
}

TEST_F(ModelFileTest, ProvenanceRoundTripIsBitExact) {
  const Model model = ProvenanceModel();
  ASSERT_EQ(model.inputs[0].segments.size(), 2u);
  const std::string path = dir_.File("p.yaml");
  SaveModel(path, model);
  const Model loaded = LoadModel(path);
  EXPECT_TRUE(loaded.has_provenance);
  EXPECT_EQ(loaded.next_session_id, 3);  // sessions 1 and 2
  ASSERT_EQ(loaded.inputs.size(), 2u);
  EXPECT_EQ(loaded.inputs[1].path, "true");
  EXPECT_EQ(loaded.inputs[1].session, 2);
  for (size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(loaded.inputs[i].segments.size(), model.inputs[i].segments.size());
    for (size_t k = 0; k < model.inputs[i].segments.size(); ++k) {
      const ModelSegment& x = model.inputs[i].segments[k];
      const ModelSegment& y = loaded.inputs[i].segments[k];
      EXPECT_EQ(x.id, y.id);
      EXPECT_EQ(x.records, y.records);
      EXPECT_EQ(x.first_scan_id, y.first_scan_id);
      EXPECT_EQ(x.last_scan_id, y.last_scan_id);
      EXPECT_TRUE(SameBits(x.start_s, y.start_s));
      EXPECT_TRUE(SameBits(x.end_s, y.end_s));  // 0.1 / 3 * 99 is no short decimal
    }
  }
  ASSERT_EQ(loaded.contributions.size(), model.contributions.size());
  for (size_t i = 0; i < model.contributions.size(); ++i) {
    const CellContribution& x = model.contributions[i];
    const CellContribution& y = loaded.contributions[i];
    EXPECT_EQ(x.cell, y.cell);
    EXPECT_EQ(x.session, y.session);
    EXPECT_EQ(x.segment, y.segment);
    EXPECT_EQ(x.stats.rotation_deg_s.n(), y.stats.rotation_deg_s.n());
    EXPECT_TRUE(SameBits(x.stats.rotation_deg_s.mean(), y.stats.rotation_deg_s.mean()));
    EXPECT_TRUE(SameBits(x.stats.translation_mm_s.m2(), y.stats.translation_mm_s.m2()));
  }
  const std::string again = dir_.File("again.yaml");
  SaveModel(again, loaded);
  EXPECT_EQ(ReadText(again), ReadText(path));
  const std::string text = ReadText(path);
  for (const char* needle : {"contributions:", "    session: 1", "    segments:",
                             "      - {segment: 2, records: 100, skipped_no_cell: 0, "
                             "first_scan_id: 200, last_scan_id: 299, start_s: 70",
                             "  - {cell: 75, session: 1, segment: 1, first_s: "}) {
    EXPECT_NE(text.find(needle), std::string::npos) << needle << "\n" << text.substr(0, 1500);
  }
  // When each segment taught each cell: between its first and last record,
  // and exactly a record's time and scan id.
  for (const CellContribution& c : loaded.contributions) {
    ASSERT_TRUE(c.range.has_value()) << c.cell;
    const ModelSegment& s = loaded.inputs[c.session - 1].segments[c.segment - 1];
    EXPECT_GE(c.range->first_s, s.start_s);
    EXPECT_LE(c.range->last_s, s.end_s);
    EXPECT_LE(c.range->first_scan_id, c.range->last_scan_id);
    EXPECT_GE(c.range->first_scan_id, s.first_scan_id);
    EXPECT_LE(c.range->last_scan_id, s.last_scan_id);
    const ContributionRange& saved = *model.contributions[&c - &loaded.contributions[0]].range;
    EXPECT_TRUE(SameBits(c.range->first_s, saved.first_s));
    EXPECT_TRUE(SameBits(c.range->last_s, saved.last_s));
    EXPECT_EQ(c.range->last_scan_id, saved.last_scan_id);
  }
}

// Version 1 files (before provenance) still load, without provenance; their
// format has no provenance keys.
// The steps a localising model could not place ride in the file as a part
// of skipped_no_cell, written only when there are any (other models' files
// are as before), and never more than that whole.
TEST_F(ModelFileTest, NotLocalisedIsAPartOfTheSkippedRecords) {
  Model model = ProvenanceModel();
  const std::string path = dir_.File("n.yaml");
  SaveModel(path, model);
  EXPECT_EQ(ReadText(path).find("skipped_not_localised"), std::string::npos);
  ModelInput& input = model.inputs[0];
  input.skipped_no_cell += 7;
  input.skipped_not_localised = 5;
  input.segments[0].skipped_no_cell += 7;
  input.segments[0].skipped_not_localised = 5;
  input.records += 7;
  input.segments[0].records += 7;
  SaveModel(path, model);
  const Model loaded = LoadModel(path);
  EXPECT_EQ(loaded.inputs[0].skipped_not_localised, 5);
  EXPECT_EQ(loaded.inputs[0].segments[0].skipped_not_localised, 5);
  EXPECT_EQ(loaded.inputs[1].skipped_not_localised, 0);
  std::string text = ReadText(path);
  const std::string key = "skipped_not_localised: 5";
  text.replace(text.find(key), key.size(), "skipped_not_localised: 8");
  WriteText(path, text);
  const std::string error = LoadError(path);
  EXPECT_NE(error.find("inputs[0].skipped_not_localised: 8 is more than skipped_no_cell (7)"), std::string::npos)
      << error;
}

TEST_F(ModelFileTest, Version1FilesLoadWithoutProvenance) {
  const std::string path = Edited("format_version:", "format_version: 1");
  const Model loaded = LoadModel(path);
  EXPECT_FALSE(loaded.has_provenance);
  EXPECT_TRUE(loaded.contributions.empty());
  EXPECT_EQ(loaded.inputs.size(), 4u);
  EXPECT_EQ(loaded.inputs[0].session, 0);
  EXPECT_EQ(loaded.table.At(170).translation_mm_s.n(), 3);

  const std::string with = dir_.File("p.yaml");
  SaveModel(with, ProvenanceModel());
  std::string text = ReadText(with);
  text.replace(text.find("format_version: 2"), 17, "format_version: 1");
  WriteText(with, text);
  // The first provenance key of the file is refused.
  EXPECT_NE(LoadError(with).find(":19: next_session: unknown key"), std::string::npos)
      << LoadError(with);
}

TEST_F(ModelFileTest, ProvenanceValidation) {
  const std::string path = dir_.File("p.yaml");
  SaveModel(path, ProvenanceModel());
  const std::string good = ReadText(path);
  const auto edit = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    WriteText(path, text);
    return LoadError(path);
  };
  // The first `from` after `anchor`.
  const auto edit_after = [&](const std::string& anchor, const std::string& from,
                              const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from, text.find(anchor));
    EXPECT_NE(text.find(anchor), std::string::npos) << anchor;
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    WriteText(path, text);
    return LoadError(path);
  };
  // A contribution whose count does not add up to its cell's.
  std::string error = edit_after("  - {cell: 75, session: 1, segment: 1,", "translation: {n: ",
                                 "translation: {n: 1");
  EXPECT_NE(error.find(": contributions["), std::string::npos) << error;
  EXPECT_NE(error.find("translation n and rotation n differ"), std::string::npos) << error;
  error = edit("  - {cell: 75, session: 1, segment: 1,", "  - {cell: 75, session: 9, segment: 1,");
  EXPECT_NE(error.find(": contributions: contribution of cell 75, session 9.1: no such session"),
            std::string::npos)
      << error;
  error = edit("  - {cell: 75, session: 1, segment: 1,", "  - {cell: 999, session: 1, segment: 1,");
  EXPECT_NE(error.find("contributions["), std::string::npos) << error;
  EXPECT_NE(error.find(".cell: 999 outside 0..179"), std::string::npos) << error;
  error = edit_after("  - {cell: 75, session: 1, segment: 1,", "last_s: ", "last_s: -1");
  EXPECT_NE(error.find("].last_s: before first_s"), std::string::npos) << error;
  error = edit_after("  - {cell: 75, session: 1, segment: 1,", "first_scan_id: ", "first_scan_id: x");
  EXPECT_NE(error.find("].first_scan_id: "), std::string::npos) << error;
  {
    // A range with first_s but no last_s: all four keys or none.
    std::string text = good;
    const size_t key = text.find("last_s: ", text.find("  - {cell: 75, session: 1, segment: 1,"));
    ASSERT_NE(key, std::string::npos);
    text.erase(key, text.find(", ", key) + 2 - key);
    WriteText(path, text);
    error = LoadError(path);
    EXPECT_NE(error.find("].last_s: missing"), std::string::npos) << error;
  }
  // The next session id must be above every session's.
  error = edit("next_session: 3\n", "next_session: 2\n");
  // Line 19: comment, format_version, feature_model (3 + 9 parameters), units (3).
  EXPECT_NE(error.find(":19: next_session: 2 is not above session 2"), std::string::npos) << error;
  error = edit("    session: 1\n", "");
  EXPECT_NE(error.find(": inputs[0].session: missing"), std::string::npos) << error;
  error = edit("segment: 2, records: 100,", "segment: 2, records: 101,");
  EXPECT_NE(error.find("its segments have 301 records"), std::string::npos) << error;
  // A model without provenance saved as version 2 has no contributions key.
  Model plain = SampleModel();
  SaveModel(path, plain);
  EXPECT_EQ(ReadText(path).find("contributions"), std::string::npos);
  EXPECT_FALSE(LoadModel(path).has_provenance);
  // Inconsistent provenance is refused on save too.
  Model bad = ProvenanceModel();
  bad.table.Add(3, 1.0, 1.0);
  EXPECT_THROW(SaveModel(dir_.File("bad.yaml"), bad), ModelFileError);
}

// A real version 1 file, written by the learn tool before provenance existed
// (test/core/models/README.md), still loads; learning a session into it and
// removing that session again gives back its cells bit for bit.
TEST_F(ModelFileTest, RealVersion1FileLoadsAndTakesNewSessions) {
  const std::string v1 = std::string(TEST_MODELS_DIR) + "/v1_demo.yaml";
  Model model = LoadModel(v1);
  EXPECT_FALSE(model.has_provenance);
  ASSERT_EQ(model.inputs.size(), 2u);
  EXPECT_EQ(model.inputs[0].path, "demo_a.log");
  EXPECT_EQ(model.inputs[0].bytes, 64059u);
  EXPECT_EQ(model.inputs[1].records, 40);
  EXPECT_EQ(model.table.SeenCells(), 24);
  int64_t samples = 0;
  for (int c = 0; c < 180; ++c) samples += model.table.At(c).translation_mm_s.n();
  EXPECT_EQ(samples, 80);  // 40 + 40 records, all with a cell
  // As the file says: cell 30 {n: 3, mean: 2.2800000000000002, m2: 824.3137999999999}.
  EXPECT_EQ(model.table.At(30).translation_mm_s.n(), 3);
  EXPECT_EQ(model.table.At(30).translation_mm_s.mean(), 2.2800000000000002);
  EXPECT_EQ(model.table.At(30).translation_mm_s.m2(), 824.3137999999999);

  const Model before = model;
  testing_util::VectorSource session(
      "new.log", {testing_util::MakeRecord(1, 0.0, testing_util::FarScan(), 100.0, 5.0),
                  testing_util::MakeRecord(2, 0.1, testing_util::FarScan({{80, 250}}), 50.0, -5.0)});
  const PaperFeatureModel paper;
  EXPECT_EQ(LearnSession(&session, &model).session, 1);
  EXPECT_TRUE(model.has_provenance);
  EXPECT_EQ(model.inputs[0].session, 0);  // the old inputs
  const std::string path = dir_.File("upgraded.yaml");
  SaveModel(path, model);
  model = LoadModel(path);
  EXPECT_EQ(CheckProvenance(model), "");
  RemoveContribution(&model, {1, 0});
  for (int c = 0; c < 180; ++c) {
    const CellStats& got = model.table.At(c);
    const CellStats& want = before.table.At(c);
    EXPECT_EQ(got.translation_mm_s.n(), want.translation_mm_s.n()) << c;
    EXPECT_TRUE(SameBits(got.translation_mm_s.mean(), want.translation_mm_s.mean())) << c;
    EXPECT_TRUE(SameBits(got.rotation_deg_s.m2(), want.rotation_deg_s.m2())) << c;
  }
}

}  // namespace
}  // namespace bayes_imitation
