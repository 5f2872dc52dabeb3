// Model file: bit-exact round trip, atomic write, validation messages.
#include "bayes_imitation/core/model_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::ReadText;
using testing_util::TempDir;
using testing_util::WriteText;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

Model SampleModel() {
  Model model;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> v(300.0, 120.0), w(0.0, 30.0);
  for (int i = 0; i < 5000; ++i) {
    const int cell = static_cast<int>(rng() % 120);  // cells 120..179 stay unseen
    model.table.Add(cell, v(rng), w(rng));
  }
  // Awkward doubles: tiny, huge, subnormal, negative zero.
  model.table.Mutable(170).translation_mm_s = Welford::FromMoments(3, 0.1, 1.0 / 3.0);
  model.table.Mutable(170).rotation_deg_s = Welford::FromMoments(3, -1e-300, 1e300);
  model.table.Mutable(171).translation_mm_s = Welford::FromMoments(1, -0.0, 0.0);
  model.table.Mutable(171).rotation_deg_s =
      Welford::FromMoments(1, std::numeric_limits<double>::denorm_min(), 0.0);
  model.inputs.push_back({"/data/run 1.log", 123456789012ull, 5000, 17, 2});
  model.inputs.push_back({"b.log", 0, 0, 0, 0});
  model.inputs.push_back({"null", 1, 0, 0, 0});  // YAML keywords stay strings
  model.inputs.push_back({"a: b # 'c' \"d\"", 2, 0, 0, 0});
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
  EXPECT_EQ(loaded.feature_model, "paper");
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
  for (const char* needle : {"format_version: 1", "name: paper", "cell_count: 180",
                             "translation: mm/s", "rotation: deg/s", "distance_clip_mm: 600",
                             "- {cell: 179, translation: {n: 0, mean: 0, m2: 0}",
                             "mean: 0.10000000000000001"}) {
    EXPECT_NE(text.find(needle), std::string::npos) << needle;
  }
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
  Model wrong;
  wrong.table = CellTable(7);
  EXPECT_THROW(SaveModel(path, wrong), ModelFileError);
  wrong.feature_model = "nope";
  EXPECT_THROW(SaveModel(path, wrong), ModelFileError);
  EXPECT_NO_THROW(LoadModel(path));
}

TEST_F(ModelFileTest, ValidationNamesLineAndField) {
  struct Case {
    std::string prefix, replacement, field, message;
  } cases[] = {
      {"format_version:", "format_version: 2", "format_version", "unsupported version 2"},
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
  EXPECT_EQ(LoadError(path), path + ":0: file: cannot open for reading");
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

}  // namespace
}  // namespace bayes_imitation
