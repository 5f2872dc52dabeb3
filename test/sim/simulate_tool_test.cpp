// End-to-end tests of the simulate tool: runs the real binary headless.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "../common/shell_run.h"

namespace bayes_imitation {
namespace {

const std::string kSource = BAYES_IMITATION_SOURCE_DIR;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

Result Simulate(const std::string& args) {
  Result result;
  result.status = testing_util::RunShell(std::string(SIMULATE_BIN) + " " + args, &result.output);
  return result;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Last row of the trajectory CSV as numbers.
std::vector<double> LastRow(const std::string& csv) {
  std::istringstream lines(ReadFile(csv));
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty()) last = line;
  }
  std::vector<double> row;
  std::istringstream fields(last);
  std::string field;
  while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
  return row;
}

struct Demo {
  const char* world;
  double goal_x_mm, goal_y_mm, goal_theta_deg, tolerance_mm;  // from worlds/*.yaml
};

class DemoScriptTest : public ::testing::TestWithParam<Demo> {};

// The hand-planned demonstration scripts reach each paper world's goal.
TEST_P(DemoScriptTest, ReachesTheGoalAndLogsEveryScan) {
  const Demo& demo = GetParam();
  const std::string dir = ::testing::TempDir();
  const std::string log = dir + "/" + demo.world + ".log", csv = dir + "/" + demo.world + ".csv";
  const Result r = Simulate(std::string("--world ") + demo.world + " --script " + kSource + "/worlds/scripts/" +
                            demo.world + "_demo.txt --seconds 60 --log " + log + " --trajectory " + csv);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("outcome: goal_reached"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("real-time factor"), std::string::npos);

  // The last row is the last scan before the goal counted: up to 0.1 s (30 mm) earlier.
  const std::vector<double> last = LastRow(csv);  // time, x, y, theta, ...
  ASSERT_GE(last.size(), 4u);
  EXPECT_LE(std::hypot(last[1] - demo.goal_x_mm, last[2] - demo.goal_y_mm), demo.tolerance_mm + 60);
  // Scans every 0.1 s from t = 0 in the log, read back with the core reader.
  ScanLogReader reader(log);
  ScanLogRecord record;
  int64_t count = 0;
  while (reader.Next(&record)) {
    EXPECT_NEAR(record.time_s, 0.1 * count, 1e-6);
    ++count;
  }
  EXPECT_GT(count, 100);
}

INSTANTIATE_TEST_SUITE_P(PaperWorlds, DemoScriptTest,
                         ::testing::Values(Demo{"scenario1", 4700, 450, -90, 250},
                                           Demo{"scenario2", 4700, 1650, 90, 250},
                                           Demo{"scenario3", 3000, 450, 180, 300}));

TEST(SimulateToolTest, SameSeedSameLogOtherSeedOtherLog) {
  const std::string dir = ::testing::TempDir();
  const std::string args = "--world scenario1 --script " + kSource +
                           "/worlds/scripts/scenario1_demo.txt --seconds 10 --noise 20 --dropout 0.05 --log ";
  ASSERT_EQ(Simulate(args + dir + "/a.log --seed 5").status, 0);
  ASSERT_EQ(Simulate(args + dir + "/b.log --seed 5").status, 0);
  ASSERT_EQ(Simulate(args + dir + "/c.log --seed 6").status, 0);
  EXPECT_EQ(ReadFile(dir + "/a.log"), ReadFile(dir + "/b.log"));
  EXPECT_NE(ReadFile(dir + "/a.log"), ReadFile(dir + "/c.log"));
}

TEST(SimulateToolTest, DrivesFromAModelThroughThePolicy) {
  // Every cell: 300 mm/s straight on. In the box the robot starts 1850 mm
  // from the east wall: 1 s of ramp (150 mm), then 1700 mm at 300 mm/s,
  // so it hits the wall at about 6.67 s.
  Model model = Model::Named("paper");
  for (int cell = 0; cell < model.table.CellCount(); ++cell) {
    model.table.Add(cell, 300, 0);
    model.table.Add(cell, 300, 0);
  }
  const std::string path = ::testing::TempDir() + "/straight.yaml";
  SaveModel(path, model);
  // The box world's goal (3500, 1500) lies on the way: do not stop there.
  const Result r = Simulate("--world box --model " + path + " --seconds 20 --no-stop-at-goal");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("outcome: bumped into wall_east at t=6.6"), std::string::npos) << r.output;
}

TEST(SimulateToolTest, VariedStartsComeFromTheStartRegion) {
  const std::string csv = ::testing::TempDir() + "/varied.csv";
  const Result r = Simulate("--world scenario1 --start-region around_q0 --seed 3 --seconds 0.1 --script " + kSource +
                            "/worlds/scripts/scenario1_demo.txt --trajectory " + csv);
  ASSERT_EQ(r.status, 0) << r.output;
  std::istringstream lines(ReadFile(csv));
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  std::vector<double> row;
  std::istringstream fields(first);
  std::string field;
  while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
  ASSERT_GE(row.size(), 4u);
  // around_q0: x 300..700, y 1300..1800, heading -135..-45 (worlds/scenario1.yaml).
  EXPECT_GE(row[1], 300);
  EXPECT_LE(row[1], 700);
  EXPECT_GE(row[2], 1300);
  EXPECT_LE(row[2], 1800);
  EXPECT_GE(row[3], -135);
  EXPECT_LE(row[3], -45);
}

TEST(SimulateToolTest, BadInputExitsNonZeroWithAClearMessage) {
  EXPECT_EQ(Simulate("--help").status, 0);
  Result r = Simulate("--script x");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--world is required"), std::string::npos) << r.output;
  r = Simulate("--world scenario1 --script x --model y");
  EXPECT_EQ(r.status, 2);
  // A bad input file is exit 1 (the tools' contract), a bad command line 2.
  r = Simulate("--world " + kSource + "/test/sim/invalid_worlds/bad_number.yaml --script x");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad_number.yaml:4: arena.width_mm"), std::string::npos) << r.output;
  r = Simulate("--world scenario1 --script /nonexistent/script.txt");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/script.txt:0: (file): cannot open"), std::string::npos) << r.output;
  r = Simulate("--world scenario1 --script x --seconds soon");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--seconds: expected a number"), std::string::npos) << r.output;
  r = Simulate("--world scenario1 --script x --frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown option --frobnicate"), std::string::npos) << r.output;
}

TEST(SimulateToolTest, SecondsOutOfRangeAreRejectedNotReportedAsTimedOut) {
  // 1e300 s is 1e302 steps: the step count overflowed and the run "timed out" at t = 0.
  for (const char* seconds : {"1e300", "inf", "-1", "0", "604801"}) {
    const Result r = Simulate("--world scenario1 --script " + kSource + "/worlds/scripts/scenario1_demo.txt --seconds " +
                              seconds);
    EXPECT_EQ(r.status, 2) << seconds << ": " << r.output;
    EXPECT_NE(r.output.find("--seconds"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("timed_out"), std::string::npos) << r.output;
  }
  // A short run still times out after simulating: 0.5 s is 5 scans after the first at t = 0.
  const Result r = Simulate("--world scenario1 --script " + kSource + "/worlds/scripts/scenario1_demo.txt --seconds 0.5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("outcome: timed_out after 0.5 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("scans 6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("simulated 0.5 s"), std::string::npos) << r.output;
}

// Box2D aborted (exit 134) on these worlds (issue 15); the loader names the
// obstacle and the rule instead. (1 or 2: the exit code of a bad input file
// is being unified elsewhere.)
TEST(SimulateToolTest, ShapesBox2DCannotHoldAreAClearErrorNotAnAbort) {
  const std::string script = kSource + "/worlds/scripts/scenario1_demo.txt";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"thin_box", ":7: obstacles[0].box.size_mm: obstacle 'sliver' is 1 x 400 mm, Box2D needs sides of at least 10 mm"},
      {"tiny_triangle", ":7: obstacles[0].polygon_mm: obstacle 'crumb': vertices 0 and 1 are 2 mm apart"},
      {"collinear_sliver", ":7: obstacles[0].polygon_mm: obstacle 'needle': polygon must be convex with no "
                           "near-collinear vertex"},
      {"thin_wall", ":4: arena.wall_thickness_mm: must be in [10, 10000], got 1"}};
  for (const auto& [world, expected] : cases) {
    const Result r =
        Simulate("--world " + kSource + "/test/sim/invalid_worlds/" + world + ".yaml --script " + script);
    EXPECT_TRUE(r.status == 1 || r.status == 2) << world << ": exit " << r.status << "\n" << r.output;
    EXPECT_NE(r.output.find(world + ".yaml" + expected), std::string::npos) << r.output;
  }
}

// 1e12 trials wrapped into a negative int ("must not be negative").
TEST(EvaluateToolTest, TrialCountBeyondAnIntIsAClearError) {
  std::string output;
  EXPECT_EQ(testing_util::RunShell(std::string(EVALUATE_BIN) + " --world scenario1 --model x --trials 1e12", &output),
            2);
  EXPECT_NE(output.find("--trials: 1e12 is more than 1000000"), std::string::npos) << output;
}

// The odometry and kidnap options: exit 2 naming the option; a world without
// a route: exit 1 naming the file and the field.
TEST(EvaluateToolTest, OdometryKidnapAndRouteErrorsAreClear) {
  const auto run = [](const std::string& args) {
    FILE* pipe = popen((std::string(EVALUATE_BIN) + " " + args + " 2>&1").c_str(), "r");
    std::string output;
    std::array<char, 4096> buffer;
    size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
    return std::make_pair(WEXITSTATUS(pclose(pipe)), output);
  };
  const std::string model = kSource + "/test/core/models/v1_demo.yaml";
  const std::pair<std::string, std::string> usage[] = {
      {"--odometry-origin odom", "--odometry-origin: expected start or world, got 'odom'"},
      {"--odometry-scale-error 100", "--odometry-scale-error must be in (-100, 100) percent"},
      {"--odometry-drift fast", "--odometry-drift: expected a number, got 'fast'"},
      {"--kidnap-at -1", "--kidnap-at must not be negative"}};
  for (const auto& [args, expected] : usage) {
    const auto [status, output] = run("--world scenario1 --model " + model + " --trials 1 " + args);
    EXPECT_EQ(status, 2) << args << "\n" << output;
    EXPECT_NE(output.find(expected), std::string::npos) << output;
  }
  const auto [status, output] = run("--world box --model " + model + " --trials 1");
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("box.yaml:0: route: world 'box' has no route"), std::string::npos) << output;
}

// A run from a start drawn in the start region: the simulator's scan at the
// world's start pose is not the run's, so the log's ids start at 1 and the
// summary's scan count is the log's record count, as for a run from q0.
TEST(SimulateToolTest, ARunPlacedInTheStartRegionCountsItsOwnScans) {
  const std::string log = ::testing::TempDir() + "/region_run.log";
  const Result r = Simulate("--world scenario1 --script " + kSource +
                            "/worlds/scripts/scenario1_demo.txt --start-region around_q0 --seed 3 --seconds 2 --log " +
                            log);
  ASSERT_EQ(r.status, 0) << r.output;
  ScanLogReader reader(log);
  ScanLogRecord record;
  int64_t records = 0, first_id = -1;
  while (reader.Next(&record)) {
    if (first_id < 0) first_id = record.scan_id;
    ++records;
  }
  EXPECT_EQ(first_id, 1);
  EXPECT_EQ(records, 21);  // t = 0, 0.1, ..., 2.0 s
  EXPECT_NE(r.output.find(", scans 21\n"), std::string::npos) << r.output;
}

// The summary row is RFC 4180: a label with commas and quotes stays one
// field. Read back by Python's csv module (an independent reader), every row
// has the header's column count and the label as given.
TEST(EvaluateToolTest, SummaryQuotesTheLabel) {
  const std::string dir = ::testing::TempDir() + "/summary_quoting";
  std::string output;
  ASSERT_EQ(testing_util::RunShell("rm -rf " + dir + " && mkdir -p " + dir, &output), 0);
  const std::string summary = dir + "/summary.csv";
  const std::string model = kSource + "/test/core/models/v1_demo.yaml";
  for (int i = 0; i < 2; ++i) {  // the second run appends a row below the header
    ASSERT_EQ(testing_util::RunShell(std::string(EVALUATE_BIN) + " --world scenario1 --model " + model +
                                         " --trials 1 --summary " + summary +
                                         " --label 'S1, seed 3 \"quick\"'",
                                     &output),
              0)
        << output;
  }
  const std::string text = ReadFile(summary);
  EXPECT_NE(text.find("\n\"S1, seed 3 \"\"quick\"\"\",scenario1,"), std::string::npos) << text;
  ASSERT_EQ(testing_util::RunShell("/usr/bin/python3 -c 'import csv, sys; rows = list(csv.reader(open(sys.argv[1]))); "
                                   "print(len(rows), set(len(r) for r in rows), rows[1][0], rows[2][0], sep=\"|\")' " +
                                       summary,
                                   &output),
            0)
      << output;
  const size_t columns = std::count(text.begin(), text.begin() + text.find('\n'), ',') + 1;
  EXPECT_EQ(output, "3|{" + std::to_string(columns) + "}|S1, seed 3 \"quick\"|S1, seed 3 \"quick\"\n");
}

}  // namespace
}  // namespace bayes_imitation
