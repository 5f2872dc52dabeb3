// The tools (learn, inspect, cells, explain, merge, unlearn) on a localising
// model's logs, end to end: logs of the simulator's scenario 1 driven by the
// demonstration script with RosAria-style odometry (zero at each run's
// start), so the place model's map is built from the first and the second
// run must be localised in it first.
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/localisation/place_map.h"
#include "bayes_imitation/core/localisation/place_mapper.h"
#include "bayes_imitation/core/learning/model.h"
#include "../common/shell_run.h"
#include "../core/core_test_util.h"

namespace bayes_imitation {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

class PlaceToolsTest : public ::testing::Test {
 protected:
  testing_util::ShellRun Run(const std::string& command) { return testing_util::RunShell(command, dir_.File("err")); }

  // A log of the demonstration script: from q0 (the first run, 20 s) or from
  // the varied start region (a second run; it bumps after a few seconds,
  // which ends the log), optionally with beam dropouts.
  std::string Log(const std::string& name, bool varied, double dropout = 0.0, double varied_s = 10.0) {
    const std::string path = dir_.File(name);
    std::string command = std::string(SIMULATE_BIN) + " --world scenario1 --script " + kSource +
                          "/worlds/scripts/scenario1_demo.txt --odometry-origin start --log " + path;
    command += varied ? " --seconds " + std::to_string(varied_s) + " --start-region around_q0 --seed 3"
                      : " --seconds 20";
    if (dropout > 0) command += " --dropout " + std::to_string(dropout);
    const testing_util::ShellRun run = Run(command);
    EXPECT_EQ(run.status, 0) << run.out << run.err;
    return path;
  }

  testing_util::TempDir dir_;
};

// learn counts a localising model's steps that never got a place apart
// from scans with too few readings. The first run makes the map (every step
// placed); a later run gets no place before the mapper has localised it for
// kMinLocalisingSteps scans (docs/models.md, "The map"), so at least that
// many of its first steps, less one, wait; once it is placed they are learned
// late (their place carried back by the odometry). A run that ends before
// (0.8 s: 8 scans) leaves all its steps not localised. The scans without a
// cell are exactly those the paper model (the same scan part, no place)
// finds no cell for.
constexpr int kNeverPlacedBefore = localisation::PlaceMapper::kMinLocalisingSteps - 1;

TEST_F(PlaceToolsTest, LearnCountsNotLocalisedApartFromScansWithoutACell) {
  const std::string first = Log("first.log", false), second = Log("second.log", true);
  const std::string model = dir_.File("place.yaml");
  testing_util::ShellRun run = Run(std::string(LEARN_BIN) + " " + first + " " + second +
                                   " --feature-model place -o " + model);
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  Model learned = LoadModel(model);
  ASSERT_EQ(learned.inputs.size(), 2u);
  EXPECT_EQ(learned.inputs[0].skipped_not_localised, 0);
  EXPECT_EQ(learned.inputs[1].skipped_not_localised, 0);  // its first steps were learned late
  EXPECT_EQ(run.out.find("not localised"), std::string::npos) << run.out;

  const std::string brief = Log("brief.log", true, 0.0, 0.8);
  run = Run(std::string(LEARN_BIN) + " " + first + " " + brief + " --feature-model place -o " + model);
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  learned = LoadModel(model);
  ASSERT_EQ(learned.inputs.size(), 2u);
  EXPECT_GE(learned.inputs[1].records, 8);
  EXPECT_EQ(learned.inputs[1].skipped_not_localised, learned.inputs[1].records);
  EXPECT_LE(learned.inputs[1].skipped_not_localised, learned.inputs[1].skipped_no_cell);
  const std::string count = std::to_string(learned.inputs[1].skipped_not_localised);
  EXPECT_NE(run.out.find(count + " not localised (the place was not known yet)"), std::string::npos) << run.out;
  run = Run(std::string(INSPECT_BIN) + " " + model);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find(count + " not localised"), std::string::npos) << run.out;

  // Half the beams dropped in the second run: many scans have no cell of
  // their own; learn's "without a cell" is the paper model's count.
  const std::string dropped = Log("dropped.log", true, 0.5);
  run = Run(std::string(LEARN_BIN) + " " + first + " " + dropped + " --feature-model place -o " + model);
  ASSERT_EQ(run.status, 0) << run.err;
  const Model place = LoadModel(model);
  run = Run(std::string(LEARN_BIN) + " " + first + " " + dropped + " --feature-model paper -o " +
            dir_.File("paper.yaml"));
  ASSERT_EQ(run.status, 0) << run.err;
  const Model paper = LoadModel(dir_.File("paper.yaml"));
  ASSERT_GT(paper.inputs[1].skipped_no_cell, 5);
  EXPECT_EQ(place.inputs[1].skipped_no_cell - place.inputs[1].skipped_not_localised, paper.inputs[1].skipped_no_cell);
  EXPECT_EQ(paper.inputs[1].skipped_not_localised, 0);
  EXPECT_NE(run.out.find(std::to_string(paper.inputs[1].skipped_no_cell) + " without a cell"), std::string::npos);
  EXPECT_EQ(run.out.find("not localised"), std::string::npos) << run.out;  // a model without a place never says it
}

// Two place models learned apart have maps of their own: node k of one is
// not node k of the other, so merge refuses them, naming both files, and
// writes nothing; a model merges with one of the same map (itself). unlearn
// takes a session out of the CPT, keeps the map and says so.
TEST_F(PlaceToolsTest, MergeRefusesDifferentMapsAndUnlearnKeepsTheMap) {
  const std::string first = Log("first.log", false), second = Log("second.log", true);
  const std::string a = dir_.File("a.yaml"), b = dir_.File("b.yaml"), both = dir_.File("both.yaml");
  ASSERT_EQ(Run(std::string(LEARN_BIN) + " " + first + " --feature-model place -o " + a).status, 0);
  ASSERT_EQ(Run(std::string(LEARN_BIN) + " " + second + " --feature-model place -o " + b).status, 0);
  ASSERT_NE(LoadModel(a).features().LearnedText(), LoadModel(b).features().LearnedText());
  const std::string out = dir_.File("merged.yaml");
  testing_util::ShellRun run = Run(std::string(MERGE_BIN) + " " + a + " " + b + " -o " + out);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(b + " and " + a + " do not merge: what the models learned beside the CPT"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("the place model's map) differs"), std::string::npos) << run.err;
  EXPECT_FALSE(std::ifstream(out).good());
  run = Run(std::string(MERGE_BIN) + " " + a + " " + a + " -o " + out);
  ASSERT_EQ(run.status, 0) << run.err;
  const Model doubled = LoadModel(out), single = LoadModel(a);
  EXPECT_EQ(doubled.features().LearnedText(), single.features().LearnedText());
  EXPECT_EQ(doubled.inputs.size(), 2u);
  for (int c = 0; c < single.table.CellCount(); ++c) {
    ASSERT_EQ(doubled.table.At(c).translation_mm_s.n(), 2 * single.table.At(c).translation_mm_s.n()) << c;
  }

  // Both runs in one model (the second localised in the first's map), then
  // session 2 unlearned: the CPT is session 1's alone, the map is kept.
  ASSERT_EQ(Run(std::string(LEARN_BIN) + " " + first + " " + second + " --feature-model place -o " + both).status, 0);
  const std::string without = dir_.File("without.yaml");
  run = Run(std::string(UNLEARN_BIN) + " " + both + " --session 2 -o " + without);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("kept what place learned beside the CPT (feature_model.learned, its map)"), std::string::npos)
      << run.out;
  const Model learned = LoadModel(both), unlearned = LoadModel(without);
  EXPECT_EQ(unlearned.features().LearnedText(), learned.features().LearnedText());
  ASSERT_EQ(unlearned.inputs.size(), 1u);
  // Session 1's cells are those of learning first.log alone (the first run
  // makes the map whatever comes after), so the CPT is a's.
  for (int c = 0; c < single.table.CellCount(); ++c) {
    ASSERT_EQ(unlearned.table.At(c).translation_mm_s.n(), single.table.At(c).translation_mm_s.n()) << c;
  }
  // A model without a map says nothing of one.
  const std::string paper = dir_.File("paper.yaml");
  ASSERT_EQ(Run(std::string(LEARN_BIN) + " " + first + " " + second + " --feature-model paper -o " + paper).status, 0);
  run = Run(std::string(UNLEARN_BIN) + " " + paper + " --session 2 -o " + without);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.find("kept"), std::string::npos) << run.out;
}

// Lines "scan K: ..." of the cells tool, by K (the last with that id).
std::map<int, std::string> CellLines(const std::string& out) {
  std::map<int, std::string> lines;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("scan ", 0) == 0) lines[std::stoi(line.substr(5))] = line;
  }
  return lines;
}

// cells and explain show a place model's cells: cells by name runs the
// learning pass over the log in order (the cells learn puts the records
// into: its histogram is the learned CPT's counts, and the steps before the
// second run is localised say so); with --model, and explain, run the
// model's tracker in its map as the runtime does.
TEST_F(PlaceToolsTest, CellsAndExplainShowThePlaceCells) {
  const std::string first = Log("first.log", false), second = Log("second.log", true);
  // One log of two runs (the second's time starts again at 0: a new run).
  const std::string both = dir_.File("both.log");
  ASSERT_EQ(Run("(cat " + first + "; tail -n +2 " + second + ") > " + both).status, 0);
  const std::string model = dir_.File("both.yaml");
  ASSERT_EQ(Run(std::string(LEARN_BIN) + " " + both + " --feature-model place -o " + model).status, 0);
  const Model learned = LoadModel(model);
  ASSERT_EQ(learned.inputs.size(), 1u);
  ASSERT_EQ(learned.inputs[0].segments.size(), 2u);

  testing_util::ShellRun run = Run(std::string(CELLS_BIN) + " " + both + " --feature-model place");
  ASSERT_EQ(run.status, 0) << run.err;
  std::map<int, int64_t> histogram;
  int64_t not_known = 0, records = 0, late = 0;
  std::istringstream in(run.out);
  std::string line;
  while (std::getline(in, line)) {
    ++records;
    EXPECT_EQ(line.find("fewer than half"), std::string::npos) << line;  // every scan is clean
    if (line.find("no cell (place not known yet)") != std::string::npos) {
      ++not_known;
      continue;
    }
    const size_t at = line.find(": cell ");
    ASSERT_NE(at, std::string::npos) << line;
    ++histogram[std::stoi(line.substr(at + 7))];
    if (line.find("(placed late)") != std::string::npos) ++late;
    EXPECT_NE(line.find("| place node "), std::string::npos) << line;
  }
  EXPECT_EQ(records, learned.inputs[0].records);
  EXPECT_EQ(not_known, learned.inputs[0].skipped_not_localised);
  EXPECT_GE(not_known + late, kNeverPlacedBefore);  // the second run's first steps waited for its place
  EXPECT_GT(late, 0);
  for (int c = 0; c < learned.table.CellCount(); ++c) {
    const int64_t n = learned.table.At(c).translation_mm_s.n();
    if (n > 0 || histogram.count(c)) {
      EXPECT_EQ(histogram[c], n) << "cell " << c;
    }
  }

  // The tracker in the learned map: from the second run's first scan on it
  // has a place (the filter starts from the taught starts), and explain
  // names the cell cells --model gives at that scan.
  run = Run(std::string(CELLS_BIN) + " " + second + " --model " + model);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::map<int, std::string> tracked = CellLines(run.out);
  ASSERT_TRUE(tracked.count(30));
  for (const auto& [id, text] : tracked) EXPECT_NE(text.find("| place node "), std::string::npos) << text;
  const std::string cell = tracked.at(30).substr(tracked.at(30).find(": cell ") + 7);
  run = Run(std::string(EXPLAIN_BIN) + " " + model + " --log " + second + " --scan 30");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("  place ("), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("(the model's filter over the log up to this scan)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\ncell " + cell.substr(0, cell.find(' ')) + ": "), std::string::npos) << run.out << cell;
  EXPECT_EQ(Run(std::string(CELLS_BIN) + " " + second + " --model " + model + " --feature-model place").status, 2);
}

// A run-mode log holds only the operator's takeovers: a takeover is a gap in
// the log, not a new run from a start. Written with the recorder's run clock
// (runTime:), learn sees the takeover's run time go on (as teach in process
// does), so the place mapper never takes it as a taught start (a start is a
// run whose first step is within its first second); without runTime the
// record after the gap had run time 0 and the mapper could add the takeover
// as a second start (it did here before this change).
TEST_F(PlaceToolsTest, ATakeoverIsNoTaughtStartWhenTheLogHasTheRunTime) {
  const std::string full = dir_.File("full.log");
  ASSERT_EQ(Run(std::string(SIMULATE_BIN) + " --world scenario1 --script " + kSource +
                "/worlds/scripts/scenario1_demo.txt --odometry-origin start --seconds 40 --log " + full)
                .status,
            0);
  // The robot drove alone from 20 to 25 s: those records are not in the log.
  const std::string takeover = dir_.File("takeover.log"), old = dir_.File("old.log");
  {
    ScanLogReader reader(full);
    ScanLogWriter with(takeover), without(old);
    ScanLogRecord record;
    int dropped = 0;
    while (reader.Next(&record)) {
      ASSERT_TRUE(record.run_time_s) << "simulate writes runTime:";
      EXPECT_DOUBLE_EQ(*record.run_time_s, record.time_s);  // one run from t = 0
      if (record.time_s >= 20.0 && record.time_s < 25.0) {
        ++dropped;
        continue;
      }
      with.Write(record);
      record.run_time_s.reset();
      without.Write(record);
    }
    ASSERT_EQ(dropped, 50);
  }
  for (const std::string& log : {takeover, old}) {
    ASSERT_EQ(Run(std::string(LEARN_BIN) + " " + log + " --feature-model place -o " + log + ".yaml").status, 0);
  }
  const Model tracked = LoadModel(takeover + ".yaml"), anew = LoadModel(old + ".yaml");
  ASSERT_EQ(tracked.inputs[0].segments.size(), 2u);  // the takeover is still a segment of its own
  ASSERT_EQ(anew.inputs[0].segments.size(), 2u);
  EXPECT_EQ(localisation::PlaceMap::FromText(tracked.features().LearnedText()).starts.size(), 1u);  // q0 only
}

}  // namespace
}  // namespace bayes_imitation
