// The tools (learn, inspect, cells, explain, merge, unlearn) on a localising
// model's logs, end to end: logs of the simulator's scenario 1 driven by the
// demonstration script with RosAria-style odometry (zero at each run's
// start), so the place model's map is built from the first and the second
// run must be localised in it first.
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/io/model_file.h"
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
  std::string Log(const std::string& name, bool varied, double dropout = 0.0) {
    const std::string path = dir_.File(name);
    std::string command = std::string(SIMULATE_BIN) + " --world scenario1 --script " + kSource +
                          "/worlds/scripts/scenario1_demo.txt --odometry-origin start --log " + path;
    command += varied ? " --seconds 10 --start-region around_q0 --seed 3" : " --seconds 20";
    if (dropout > 0) command += " --dropout " + std::to_string(dropout);
    const testing_util::ShellRun run = Run(command);
    EXPECT_EQ(run.status, 0) << run.out << run.err;
    return path;
  }

  testing_util::TempDir dir_;
};

// learn counts a localising model's steps before it knew the place apart
// from scans with too few readings. The first run makes the map (every step
// placed); a later run gets no place until the filter has been tight for 10
// scans after at least 10 (docs/models.md, "The map"), so at least its first
// 19 steps are not localised. The scans without a cell are exactly those the
// paper model (the same scan part, no place) finds no cell for.
TEST_F(PlaceToolsTest, LearnCountsNotLocalisedApartFromScansWithoutACell) {
  const std::string first = Log("first.log", false), second = Log("second.log", true);
  const std::string model = dir_.File("place.yaml");
  testing_util::ShellRun run = Run(std::string(LEARN_BIN) + " " + first + " " + second +
                                   " --feature-model place -o " + model);
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  const Model learned = LoadModel(model);
  ASSERT_EQ(learned.inputs.size(), 2u);
  EXPECT_EQ(learned.inputs[0].skipped_not_localised, 0);
  EXPECT_GE(learned.inputs[1].skipped_not_localised, 19);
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
  EXPECT_GT(place.inputs[1].skipped_not_localised, 0);
  EXPECT_EQ(place.inputs[1].skipped_no_cell - place.inputs[1].skipped_not_localised, paper.inputs[1].skipped_no_cell);
  EXPECT_EQ(paper.inputs[1].skipped_not_localised, 0);
  EXPECT_NE(run.out.find(std::to_string(paper.inputs[1].skipped_no_cell) + " without a cell"), std::string::npos);
  EXPECT_EQ(run.out.find("not localised"), std::string::npos) << run.out;  // a model without a place never says it
}

}  // namespace
}  // namespace bayes_imitation
