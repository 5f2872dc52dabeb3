// The learn, inspect, cells, merge, unlearn and explain executables: exit
// codes, messages, exact CSV headers, merge == learning on the concatenated
// logs, un-teaching a session, the coverage plot.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "tool_test_fixture.h"

#ifndef LEARN_EXE
#error "LEARN_EXE, INSPECT_EXE, CELLS_EXE, MERGE_EXE, UNLEARN_EXE, EXPLAIN_EXE must be defined"
#endif

namespace bayes_imitation {
namespace {

using namespace testing_util;  // FarScan, TempDir, ReadText, ...

class ToolsTest : public ToolTest {
 protected:
  ToolRun Exec(const std::string& exe, const std::string& args) { return Shell(std::string(exe) + " " + args); }

  // A log of `count` records spread over four cells with random velocities.
  std::string MakeLog(const std::string& name, int first_id, int count, uint64_t seed) {
    const std::string path = dir_.File(name);
    ScanLogWriter writer(path);
    AppendRecords(&writer, first_id, count, seed);
    return path;
  }
  static void AppendRecords(ScanLogWriter* writer, int first_id, int count, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> v(300.0, 50.0), w(0.0, 15.0);
    const Scan scans[] = {FarScan(), FarScan({{80, 250}}), FarScan({{0, 700}, {160, 450}}),
                          FarScan({{79, 120}, {80, 580}})};
    for (int i = 0; i < count; ++i) {
      ScanLogRecord r;
      r.scan_id = first_id + i;
      r.time_s = 0.1 * r.scan_id;
      r.scan = scans[rng() % 4];
      r.trans_mm_s = std::round(v(rng) * 100.0) / 100.0;
      r.rot_deg_s = std::round(w(rng) * 100.0) / 100.0;
      writer->Write(r);
    }
  }
};

TEST_F(ToolsTest, HelpExitsZero) {
  for (const char* exe : {LEARN_EXE, INSPECT_EXE, CELLS_EXE, MERGE_EXE, UNLEARN_EXE, EXPLAIN_EXE}) {
    const ToolRun run = Exec(exe, "--help");
    EXPECT_EQ(run.status, 0) << exe;
    EXPECT_EQ(run.out.rfind("Usage: ", 0), 0u) << run.out;
    EXPECT_EQ(Exec(exe, "-h").status, 0);
  }
}

// learn --list-models: one model a line, its name and its help line, in the
// order of docs/models.md's table; learn --help lists the same names.
TEST_F(ToolsTest, LearnListsTheRegisteredModels) {
  const ToolRun run = Exec(LEARN_EXE, "--list-models");
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream lines(run.out);
  std::vector<std::string> names;
  for (std::string line; std::getline(lines, line);) {
    const size_t space = line.find("  ");
    ASSERT_NE(space, std::string::npos) << line;
    EXPECT_GT(line.size(), space + 10) << "no help line: " << line;
    names.push_back(line.substr(0, space));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"paper", "side_weighted", "cones", "memory", "config", "mixture",
                                             "phase", "place", "config_side", "place_side", "config_place",
                                             "trail"}));
  // docs/models.md: memory, config, mixture, phase, place and config_place back off to paper,
  // place_side to side_weighted, config_side to side_heading and then side_weighted; trail has no
  // coarse model (its nearest fallback is its back-off); config, place and the four after it need odometry.
  std::istringstream again(run.out);
  for (std::string line; std::getline(again, line);) {
    const std::string name = line.substr(0, line.find("  "));
    const bool refines =
        name == "memory" || name == "config" || name == "mixture" || name == "phase" || name == "place" ||
                         name == "config_place";
    EXPECT_EQ(line.find("; backs off to paper") != std::string::npos, refines) << line;
    const bool wall = name == "config_side" || name == "place_side";
    EXPECT_EQ(line.find("; backs off to side_weighted") != std::string::npos, name == "place_side") << line;
    // config_side's chain: (side cell, heading) first, then the side cell alone.
    EXPECT_EQ(line.find("; backs off to side_heading, then side_weighted") != std::string::npos,
              name == "config_side") << line;
    EXPECT_EQ(line.find("; needs odometry") != std::string::npos,
              name == "config" || name == "place" || name == "config_place" || name == "trail" || wall)
        << line;
  }
  const std::string help = Exec(LEARN_EXE, "--help").out;
  for (const std::string& name : names) EXPECT_NE(help.find("  " + name), std::string::npos) << name;
  EXPECT_EQ(Exec(LEARN_EXE, "--list-models x.log").status, 2);
}

TEST_F(ToolsTest, UsageErrorsExitTwo) {
  ToolRun run = Exec(LEARN_EXE, "");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("learn: error: missing LOG"), std::string::npos) << run.err;
  run = Exec(LEARN_EXE, MakeLog("a.log", 0, 3, 1) + " --feature-model paper");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("missing -o MODEL"), std::string::npos) << run.err;
  run = Exec(LEARN_EXE, dir_.File("a.log") + " -o m.yaml --feature-model fancy");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown feature model 'fancy' (known: paper, side_weighted (alias side), cones, memory, "
                         "config, mixture, phase, place, config_side, place_side, config_place, trail)"),
            std::string::npos) << run.err;
  run = Exec(INSPECT_EXE, "--bogus");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown option --bogus"), std::string::npos);
  EXPECT_EQ(Exec(INSPECT_EXE, "a b").status, 2);
  EXPECT_EQ(Exec(MERGE_EXE, "x.yaml").status, 2);  // no -o
  EXPECT_EQ(Exec(CELLS_EXE, "").status, 2);
}

// A tool whose result is its output must fail when the output cannot be
// written (a full disk: /dev/full refuses every write).
TEST_F(ToolsTest, OutputThatCannotBeWrittenIsAnError) {
  const std::string log = MakeLog("out.log", 0, 20, 3);
  ASSERT_EQ(Exec(LEARN_EXE, log + " -o " + dir_.File("out.yaml") + " --feature-model paper").status, 0);
  for (const std::string& command :
       {std::string(CELLS_EXE) + " " + log + " --csv", std::string(INSPECT_EXE) + " " +
        dir_.File("out.yaml"), std::string(EXPLAIN_EXE) + " " + dir_.File("out.yaml")}) {
    const ToolRun run = Exec(command, ">/dev/full");
    EXPECT_EQ(run.status, 1) << command;
    EXPECT_NE(run.err.find("error: cannot write to standard output"), std::string::npos)
        << command << ": " << run.err;
  }
}

TEST_F(ToolsTest, LearnReportsBadInputWithFileLineField) {
  const std::string good = MakeLog("good.log", 0, 5, 2);
  std::string text = ReadText(good);
  // Break record 3's velocities (line 1 header, 5 lines per record: line 14).
  const size_t at = text.find("velocities:", text.find("scanIId: 2"));
  text.replace(at, std::string("velocities:").size(), "velocities: x");
  const std::string bad = dir_.File("bad.log");
  WriteText(bad, text);
  const std::string model = dir_.File("m.yaml");
  ToolRun run = Exec(LEARN_EXE, bad + " -o " + model + " --feature-model paper");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("learn: error: " + bad + ":14: velocities: "), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::ifstream(model).good());  // nothing written

  run = Exec(LEARN_EXE, bad + " -o " + model + " --skip-bad-records" + " --feature-model paper");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("skipped bad record: " + bad + ":14: velocities:"), std::string::npos);
  EXPECT_NE(run.out.find("4 read"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("1 bad records"), std::string::npos) << run.out;
  const Model loaded = LoadModel(model);
  ASSERT_EQ(loaded.inputs.size(), 1u);
  EXPECT_EQ(loaded.inputs[0].records, 4);
  EXPECT_EQ(loaded.inputs[0].skipped_bad, 1);
  EXPECT_EQ(loaded.inputs[0].bytes, text.size());

  run = Exec(LEARN_EXE, dir_.File("missing.log") + " -o " + model + " --feature-model paper");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(dir_.File("missing.log") + ":0: file: cannot open"), std::string::npos);
}

// merge(learn(A), learn(B)) == learn(A + B): same n, mean and M2 up to
// rounding; learn A B (two sessions) is the very same computation as the
// merge (each cell is the merge of its sessions' contributions).
TEST_F(ToolsTest, MergeEqualsLearningOnTheConcatenation) {
  const std::string a = MakeLog("a.log", 0, 700, 3);
  const std::string b = MakeLog("b.log", 700, 500, 4);
  const std::string ab = dir_.File("ab.log");
  {
    ScanLogWriter writer(ab);
    AppendRecords(&writer, 0, 700, 3);
    AppendRecords(&writer, 700, 500, 4);
  }
  const auto m = [&](const char* name) { return dir_.File(name); };
  ASSERT_EQ(Exec(LEARN_EXE, a + " -o " + m("a.yaml") + " --feature-model paper").status, 0);
  ASSERT_EQ(Exec(LEARN_EXE, b + " -o " + m("b.yaml") + " --feature-model paper").status, 0);
  ASSERT_EQ(Exec(LEARN_EXE, ab + " -o " + m("ab.yaml") + " --feature-model paper").status, 0);
  ASSERT_EQ(Exec(LEARN_EXE, a + " " + b + " -o " + m("a_b.yaml") + " --feature-model paper").status, 0);
  const ToolRun run = Exec(MERGE_EXE, m("a.yaml") + " " + m("b.yaml") + " -o " + m("merged.yaml"));
  ASSERT_EQ(run.status, 0) << run.err;

  const Model merged = LoadModel(m("merged.yaml"));
  const Model concat = LoadModel(m("ab.yaml"));
  const Model both = LoadModel(m("a_b.yaml"));
  EXPECT_EQ(merged.table.SeenCells(), 4);
  int64_t total = 0;
  for (int c = 0; c < 180; ++c) {
    const Welford* x[] = {&merged.table.At(c).translation_mm_s, &merged.table.At(c).rotation_deg_s};
    const Welford* y[] = {&concat.table.At(c).translation_mm_s, &concat.table.At(c).rotation_deg_s};
    const Welford* z[] = {&both.table.At(c).translation_mm_s, &both.table.At(c).rotation_deg_s};
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(x[k]->n(), y[k]->n()) << "cell " << c;
      EXPECT_NEAR(x[k]->mean(), y[k]->mean(), 1e-12 * (1.0 + std::fabs(y[k]->mean())));
      EXPECT_NEAR(x[k]->m2(), y[k]->m2(), 1e-12 * (1.0 + y[k]->m2()));
      EXPECT_EQ(z[k]->n(), x[k]->n());
      EXPECT_EQ(z[k]->mean(), x[k]->mean());  // same merges in the same order: bit-exact
      EXPECT_EQ(z[k]->m2(), x[k]->m2());
    }
    total += merged.table.At(c).translation_mm_s.n();
  }
  EXPECT_EQ(total, 1200);
  ASSERT_EQ(merged.inputs.size(), 2u);
  EXPECT_EQ(merged.inputs[0].path, a);
  EXPECT_EQ(merged.inputs[1].path, b);
}

// Inputs of 16 MiB and more get progress lines on stderr; small ones none.
TEST_F(ToolsTest, LearnPrintsProgressOnBigInputs) {
  const std::string small = MakeLog("small.log", 0, 100, 8);
  ToolRun run = Exec(LEARN_EXE, small + " -o " + dir_.File("s.yaml") + " --feature-model paper");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.err, "");
  const std::string big = MakeLog("big.log", 0, 10000, 9);  // about 19 MB
  run = Exec(LEARN_EXE, big + " -o " + dir_.File("b.yaml") + " --feature-model paper");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("learn: " + big + ": 10% ("), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("learn: " + big + ": 90% ("), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("10000 read"), std::string::npos) << run.out;
}

TEST_F(ToolsTest, InspectCsvIsExact) {
  const std::string log = MakeLog("a.log", 0, 400, 5);
  const std::string model = dir_.File("m.yaml");
  ASSERT_EQ(Exec(LEARN_EXE, log + " -o " + model + " --feature-model paper").status, 0);
  const ToolRun run = Exec(INSPECT_EXE, model + " --csv");
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream lines(run.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "cell,distance,angle,n,trans_mean,trans_var,rot_mean,rot_var");
  const Model loaded = LoadModel(model);
  int rows = 0;
  while (std::getline(lines, line)) {
    int cell, distance, angle;
    long long n;
    double tm, tv, rm, rv;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,%d,%lld,%lf,%lf,%lf,%lf", &cell, &distance, &angle,
                          &n, &tm, &tv, &rm, &rv),
              8)
        << line;
    EXPECT_EQ(cell, rows);
    EXPECT_EQ(distance, cell / 30 + 1);
    EXPECT_EQ(angle, cell % 30);
    const CellStats& s = loaded.table.At(cell);
    EXPECT_EQ(n, s.translation_mm_s.n());
    if (n == 0) {
      EXPECT_EQ(line, std::to_string(cell) + "," + std::to_string(distance) + "," +
                          std::to_string(angle) + ",0,0,0,0,0");
    }
    // At least 9 significant digits.
    EXPECT_NEAR(tm, s.translation_mm_s.mean(), 1e-9 * std::fabs(s.translation_mm_s.mean()));
    EXPECT_NEAR(tv, s.translation_mm_s.m2() / std::max<double>(1, n), 1e-9 * tv);
    EXPECT_NEAR(rm, s.rotation_deg_s.mean(), 1e-9 * std::fabs(s.rotation_deg_s.mean()));
    EXPECT_NEAR(rv, s.rotation_deg_s.m2() / std::max<double>(1, n), 1e-9 * rv);
    ++rows;
  }
  EXPECT_EQ(rows, 180);

  const ToolRun table = Exec(INSPECT_EXE, model);
  EXPECT_EQ(table.status, 0);
  EXPECT_NE(table.out.find("4 of 180"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("D=3 A=15 (cones 3,0)"), std::string::npos);

  const ToolRun bad = Exec(INSPECT_EXE, log);
  EXPECT_EQ(bad.status, 1);
  EXPECT_EQ(bad.err.rfind("inspect: error: " + log + ":", 0), 0u) << bad.err;
}

TEST_F(ToolsTest, CellsCsvOfTheWorkedExamples) {
  const std::string log = dir_.File("examples.log");
  {
    ScanLogWriter writer(log);
    const Scan scans[] = {FarScan(), FarScan({{80, 250}}), FarScan({{0, 700}, {160, 450}}),
                          FarScan({{26, 300}, {27, 310}}), FarScan({{79, 120}, {80, 580}}),
                          FarScan({{100, 30}}), FarScan({{50, 10}})};
    int id = 1;
    for (const Scan& scan : scans) {
      ScanLogRecord r;
      r.scan_id = id++;
      r.scan = scan;
      writer.Write(r);
    }
    ScanLogRecord none;
    none.scan_id = 99;
    none.scan.ranges_mm.fill(0.0);  // all invalid: no cell
    writer.Write(none);
  }
  const ToolRun run = Exec(CELLS_EXE, log + " --csv" + " --feature-model paper");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out,
            "scan_id,distance,angle,cell\n"
            "1,6,0,150\n"
            "2,3,15,75\n"
            "3,5,25,145\n"
            "4,3,0,60\n"
            "5,1,12,12\n"
            "6,1,15,15\n"
            "7,6,0,150\n"
            "99,-1,-1,-1\n");
  const ToolRun readable = Exec(CELLS_EXE, log + " --feature-model paper");
  EXPECT_EQ(readable.status, 0);
  EXPECT_NE(readable.out.find("scan 99: no cell"), std::string::npos) << readable.out;
}

// Models with a context (docs/models.md) get it from the log: memory's cell is
// 3 P + rb(previous record's rotation), none at a run's start (the first
// record, or after a gap of more than 1 s).
TEST_F(ToolsTest, CellsAndExplainUseTheLogsContext) {
  const std::string log = dir_.File("memory.log");
  {
    ScanLogWriter writer(log);
    const double times[] = {0.0, 0.1, 0.2, 1.5};
    const double rotations[] = {-10.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < 4; ++i) {
      ScanLogRecord r;
      r.scan_id = i + 1;
      r.time_s = times[i];
      r.scan = FarScan({{80, 250}});  // paper cell 75
      r.trans_mm_s = 100.0;
      r.rot_deg_s = rotations[i];
      writer.Write(r);
    }
  }
  // 1: no previous -> 3 * 75 + 1 = 226; 2: previous -10 -> 225; 3: previous 0 -> 226;
  // 4: gap 1.3 s, a new run -> 226.
  const ToolRun run = Exec(CELLS_EXE, log + " --csv --feature-model memory");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "scan_id,distance,angle,cell\n1,-1,-1,226\n2,-1,-1,225\n3,-1,-1,226\n4,-1,-1,226\n");
  const std::string model = dir_.File("memory.yaml");
  ASSERT_EQ(Exec(LEARN_EXE, log + " -o " + model + " --feature-model memory").status, 0);
  const ToolRun explain = Exec(EXPLAIN_EXE, model + " --log " + log + " --scan 2");
  ASSERT_EQ(explain.status, 0) << explain.err;
  EXPECT_NE(explain.out.find("cell 225: D=3 A=15 (cones 3,0) | previous: right"), std::string::npos) << explain.out;
  EXPECT_EQ(explain.out.find("backs off"), std::string::npos) << explain.out;  // seen: used itself
  // Cell 227 (previous: left) is unseen: the robot backs off to paper cell 75, the
  // merge of 225 and 226 (x3): n 4, rotation (-10 + 0 + 0 + 0) / 4 = -2.5.
  const ToolRun unseen = Exec(EXPLAIN_EXE, model + " --cell 227");
  ASSERT_EQ(unseen.status, 0) << unseen.err;
  EXPECT_NE(unseen.out.find("backs off to coarse cell 75"), std::string::npos) << unseen.out;
  EXPECT_NE(unseen.out.find("n 4; translation 100.0 mm/s (sd 0.0); rotation -2.5 deg/s"), std::string::npos)
      << unseen.out;
}

// The test through the tools: unlearn --session 2 of a b c gives the
// model of a c (the same CSV, digit for digit).
TEST_F(ToolsTest, UnlearnASessionEqualsLearningWithoutIt) {
  const std::string a = MakeLog("a.log", 0, 600, 21), b = MakeLog("b.log", 0, 400, 22),
                    c = MakeLog("c.log", 0, 300, 23);
  const auto m = [&](const char* name) { return dir_.File(name); };
  ASSERT_EQ(Exec(LEARN_EXE, a + " " + b + " " + c + " -o " + m("abc.yaml") + " --feature-model paper").status, 0);
  ASSERT_EQ(Exec(LEARN_EXE, a + " " + c + " -o " + m("ac.yaml") + " --feature-model paper").status, 0);
  const ToolRun run = Exec(UNLEARN_EXE, m("abc.yaml") + " --session 2 -o " + m("minus_b.yaml"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("removed session 2 (" + b + "): 400 records, 400 samples from 4 cell(s)"),
            std::string::npos)
      << run.out;
  const ToolRun got = Exec(INSPECT_EXE, m("minus_b.yaml") + " --csv");
  const ToolRun want = Exec(INSPECT_EXE, m("ac.yaml") + " --csv");
  ASSERT_EQ(got.status, 0);
  EXPECT_EQ(got.out, want.out);
  const Model x = LoadModel(m("minus_b.yaml")), y = LoadModel(m("ac.yaml"));
  for (int cell = 0; cell < 180; ++cell) {
    const Welford& p = x.table.At(cell).rotation_deg_s;
    const Welford& q = y.table.At(cell).rotation_deg_s;
    EXPECT_EQ(p.n(), q.n());
    EXPECT_NEAR(p.mean(), q.mean(), 1e-9 * std::fabs(q.mean()));
    EXPECT_NEAR(p.m2(), q.m2(), 1e-9 * q.m2());
  }
  ASSERT_EQ(x.inputs.size(), 2u);
  EXPECT_EQ(x.inputs[1].path, c);
  EXPECT_EQ(x.inputs[1].session, 3);
}

// learn --add then unlearn of the added session gives back the same file.
TEST_F(ToolsTest, AddThenUnlearnIsTheIdentity) {
  const std::string a = MakeLog("a.log", 0, 500, 24), b = MakeLog("b.log", 0, 300, 25);
  const std::string model = dir_.File("m.yaml"), back = dir_.File("back.yaml");
  ASSERT_EQ(Exec(LEARN_EXE, a + " -o " + model + " --feature-model paper").status, 0);
  const std::string original = ReadText(model);
  ToolRun run = Exec(LEARN_EXE, "--add " + b + " -o " + model + " --feature-model paper");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("session 2: " + b + ", 300 records, 1 segment(s)"), std::string::npos)
      << run.out;
  EXPECT_EQ(LoadModel(model).inputs.size(), 2u);
  run = Exec(UNLEARN_EXE, model + " --session 2 -o " + back);
  ASSERT_EQ(run.status, 0) << run.err;
  // The same file but for the next session id: 2 is not given out again.
  std::string expected = original;
  const std::string next = "next_session: 2\n";
  ASSERT_NE(expected.find(next), std::string::npos) << expected.substr(0, 800);
  expected.replace(expected.find(next), next.size(), "next_session: 3\n");
  EXPECT_EQ(ReadText(back), expected);
  // Teaching again gives a new id.
  run = Exec(LEARN_EXE, "--add " + b + " -o " + back + " --feature-model paper");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("session 3: " + b), std::string::npos) << run.out;
  EXPECT_EQ(run.err.find("warning"), std::string::npos) << run.err;
  // The same file once more is learned, with a warning.
  run = Exec(LEARN_EXE, "--add " + b + " -o " + back + " --feature-model paper");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("learn: warning: " + b + " is already session 3 of the model"),
            std::string::npos)
      << run.err;
  // --add to a model that is not there, or of another feature model name.
  run = Exec(LEARN_EXE, "--add " + b + " -o " + dir_.File("none.yaml") + " --feature-model paper");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("none.yaml:0: file: cannot open"), std::string::npos) << run.err;
}

// The walkthrough of the README: a demonstration that taught a wrong turn is
// found (explain, inspect --conflicts) and removed (unlearn) without
// re-teaching from scratch.
TEST_F(ToolsTest, FindAndRemoveTheDemonstrationOfAWrongTurn) {
  const Scan far = FarScan(), obstacle = FarScan({{80, 250}});  // cells 150 and 75
  const std::string good = dir_.File("good.log"), run_log = dir_.File("run1.log");
  {
    // Teaching: straight on when free, turn left (+30 deg/s) at the obstacle.
    ScanLogWriter writer(good);
    for (int i = 0; i < 200; ++i) {
      ScanLogRecord r;
      r.scan_id = i + 1;
      r.time_s = 0.1 * i;
      const bool near = i % 4 == 0;
      r.scan = near ? obstacle : far;
      r.trans_mm_s = near ? 100 : 400;
      r.rot_deg_s = near ? 30 : 0;
      writer.Write(r);
    }
  }
  {
    // Run mode, corrections: takeover 1 at 00:05 agrees, takeover 2 at
    // 02:15-02:17 turns right (-30) at the obstacle: the bad demonstration.
    ScanLogWriter writer(run_log);
    for (int i = 0; i < 40; ++i) {
      ScanLogRecord r;
      r.scan_id = 1000 + i;
      r.time_s = i < 20 ? 5.0 + 0.1 * i : 135.0 + 0.1 * (i - 20);
      r.scan = i % 2 == 0 ? obstacle : far;
      r.trans_mm_s = i % 2 == 0 ? 100 : 400;
      r.rot_deg_s = i % 2 == 0 ? (i < 20 ? 30 : -30) : 0;
      writer.Write(r);
    }
  }
  const std::string model = dir_.File("m.yaml"), fixed = dir_.File("fixed.yaml");
  ASSERT_EQ(Exec(LEARN_EXE, good + " " + run_log + " -o " + model + " --feature-model paper").status, 0);
  EXPECT_NEAR(LoadModel(model).table.At(75).rotation_deg_s.mean(), (50 * 30 + 10 * 30 - 10 * 30) / 70.0,
              1e-12);

  ToolRun run = Exec(INSPECT_EXE, model + " --conflicts");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("cell 75  D=3 A=15 (cones 3,0)  score "), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("cell 150"), std::string::npos) << run.out;  // all agree there
  EXPECT_NE(run.out.find("session 2.2"), std::string::npos) << run.out;
  // Of its three teachers takeover 2.2 is the odd one out: -30 lies 60 from
  // the others' +30, session 1's +30 only 30 from the mean 0 of 2.1 and 2.2.
  EXPECT_NE(run.out.find("conflicts: 1 cell(s) with score >= 0.5\n"
                         "odd one out (mean furthest from the other teachers'): session 2.2 in "
                         "1 cell(s)\n"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("3 teachers, odd one out: session 2.2\n"), std::string::npos) << run.out;

  // The robot misbehaved at scan 1030 of the run: who taught that?
  run = Exec(EXPLAIN_EXE, model + " --log " + run_log + " --scan 1030");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("cell 75: D=3 A=15 (cones 3,0)"), std::string::npos) << run.out;
  const size_t bad_line = run.out.find("session 2.2");
  ASSERT_NE(bad_line, std::string::npos) << run.out;
  EXPECT_NE(run.out.find("14%", bad_line), std::string::npos) << run.out;  // 10 of 70
  // Its obstacle records are the even i = 20..38: scans 1020..1038 at 135.0..136.8 s.
  EXPECT_NE(run.out.find("-30.0 deg/s  02:15-02:16  scans 1020..1038", bad_line),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("session 1 "), std::string::npos);
  EXPECT_NE(run.out.find("conflict score"), std::string::npos);
  EXPECT_NE(run.out.find("  odd one out: session 2.2 (its mean"), std::string::npos) << run.out;
  run = Exec(EXPLAIN_EXE, model);  // the session listing names the suspect too
  EXPECT_NE(run.out.find("1 cell(s) whose teachers disagree, worst first: 75 (see"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("most often the odd one out there: session 2.2 (1 cell(s))"),
            std::string::npos)
      << run.out;

  run = Exec(UNLEARN_EXE, model + " --session 2.2 -o " + fixed);
  ASSERT_EQ(run.status, 0) << run.err;
  const Model after = LoadModel(fixed);
  EXPECT_EQ(after.table.At(75).rotation_deg_s.n(), 60);
  EXPECT_EQ(after.table.At(75).rotation_deg_s.mean(), 30.0);
  EXPECT_EQ(after.table.At(75).rotation_deg_s.m2(), 0.0);
  ASSERT_EQ(after.inputs.size(), 2u);
  EXPECT_EQ(after.inputs[1].records, 20);  // takeover 1 stays
  run = Exec(EXPLAIN_EXE, fixed + " --cell 75");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out.find("session 2.2"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("rotation 30.0 deg/s (sd 0.0)"), std::string::npos) << run.out;
  // Cell 45 (D 2, cones 3,0) is unseen: the nearest seen cell with the same
  // Angle is 75 (one Distance up), so the robot drives as taught there.
  run = Exec(EXPLAIN_EXE, fixed + " --cell 45");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("not taught"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("the robot drives as in cell 75:\ncell 75: D=3 A=15"), std::string::npos)
      << run.out;
  run = Exec(EXPLAIN_EXE, fixed);  // the session listing
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("session 2  " + run_log + ": 20 records, 1 segment(s)"),
            std::string::npos)
      << run.out;
}

// Reads the width and height of a PNG's IHDR chunk.
bool PngSize(const std::string& bytes, uint32_t* width, uint32_t* height) {
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      bytes.compare(12, 4, "IHDR") != 0) {
    return false;
  }
  const auto be32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  *width = be32(16);
  *height = be32(20);
  return true;
}

TEST_F(ToolsTest, InspectPlotWritesA1200By900Png) {
  const std::string a = MakeLog("a.log", 0, 300, 26), b = MakeLog("b.log", 0, 300, 27);
  const std::string model = dir_.File("m.yaml"), png = dir_.File("coverage map.png");
  ASSERT_EQ(Exec(LEARN_EXE, a + " " + b + " -o " + model + " --feature-model paper").status, 0);
  const ToolRun run = Exec(INSPECT_EXE, model + " --plot '" + png + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("inspect: wrote " + png), std::string::npos);
  uint32_t width = 0, height = 0;
  ASSERT_TRUE(PngSize(ReadText(png), &width, &height));
  EXPECT_EQ(width, 1200u);
  EXPECT_EQ(height, 900u);
  const ToolRun bad = Exec(INSPECT_EXE, model + " --plot " + dir_.File("no/such/dir/x.png"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("inspect: error: "), std::string::npos);
  // A model refining the paper's is drawn per paper cell; one that does not is refused.
  const std::string mixture = dir_.File("mixture.yaml"), cones = dir_.File("cones.yaml");
  ASSERT_EQ(Exec(LEARN_EXE, a + " " + b + " -o " + mixture + " --feature-model mixture").status, 0);
  const ToolRun refined = Exec(INSPECT_EXE, mixture + " --plot " + dir_.File("mixture.png"));
  ASSERT_EQ(refined.status, 0) << refined.err;
  ASSERT_TRUE(PngSize(ReadText(dir_.File("mixture.png")), &width, &height));
  EXPECT_EQ(width, 1200u);
  ASSERT_EQ(Exec(LEARN_EXE, a + " -o " + cones + " --feature-model cones").status, 0);
  const ToolRun refused = Exec(INSPECT_EXE, cones + " --plot " + dir_.File("cones.png"));
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("this model is 'cones'"), std::string::npos) << refused.err;
}

// Models of format version 1 (no provenance): explain says so, unlearn needs
// the log and subtracts it with the inverse of the merge.
TEST_F(ToolsTest, OldModelsWithoutProvenance) {
  const std::string a = MakeLog("a.log", 0, 700, 28), b = MakeLog("b.log", 700, 500, 29);
  Learner learner(std::make_shared<PaperFeatureModel>());
  for (const std::string& path : {a, b}) {
    ScanLogReader reader(path);
    ScanLogRecord r;
    while (reader.Next(&r)) learner.Add(r.scan, r.trans_mm_s, r.rot_deg_s);
  }
  Model old = Model::Named("paper");
  old.table = learner.table();
  old.inputs.push_back(testing_util::Input(a, 1, 700, 0, 0));
  old.inputs.push_back(testing_util::Input(b, 1, 500, 0, 0));
  const std::string v1 = dir_.File("v1.yaml");
  SaveModel(v1, old);
  std::string text = ReadText(v1);
  text.replace(text.find("format_version: 2"), 17, "format_version: 1");
  WriteText(v1, text);

  ToolRun run = Exec(EXPLAIN_EXE, v1 + " --cell 75");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("no provenance"), std::string::npos) << run.out;
  run = Exec(UNLEARN_EXE, v1 + " --session 1 -o " + dir_.File("x.yaml"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("no provenance"), std::string::npos) << run.err;

  run = Exec(UNLEARN_EXE, v1 + " --log " + b + " -o " + dir_.File("minus_b.yaml"));
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(Exec(LEARN_EXE, a + " -o " + dir_.File("a.yaml") + " --feature-model paper").status, 0);
  const Model got = LoadModel(dir_.File("minus_b.yaml")), want = LoadModel(dir_.File("a.yaml"));
  ASSERT_EQ(got.inputs.size(), 1u);
  for (int cell = 0; cell < 180; ++cell) {
    for (int k = 0; k < 2; ++k) {
      const Welford& p = k ? got.table.At(cell).rotation_deg_s : got.table.At(cell).translation_mm_s;
      const Welford& q = k ? want.table.At(cell).rotation_deg_s : want.table.At(cell).translation_mm_s;
      EXPECT_EQ(p.n(), q.n()) << cell;
      EXPECT_NEAR(p.mean(), q.mean(), 1e-9 * (1.0 + std::fabs(q.mean()))) << cell;
      EXPECT_NEAR(p.m2(), q.m2(), 1e-9 * q.m2()) << cell;
    }
  }
  // Removing a log that was not learned into it is refused.
  run = Exec(UNLEARN_EXE, dir_.File("a.yaml") + " --log " + b + " -o " + dir_.File("y.yaml"));
  EXPECT_EQ(run.status, 2);  // a.yaml has provenance: --session is the way
  run = Exec(UNLEARN_EXE, dir_.File("minus_b.yaml") + " --log " + b + " -o " + dir_.File("y.yaml"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(b + " is not among the inputs of"), std::string::npos) << run.err;

  // learn --add keeps the old samples as session 0.
  run = Exec(LEARN_EXE, "--add " + b + " -o " + v1 + " --feature-model paper");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("its earlier samples are now session 0"), std::string::npos) << run.out;
  run = Exec(EXPLAIN_EXE, v1 + " --cell 75");
  EXPECT_NE(run.out.find("learned before provenance"), std::string::npos) << run.out;
}

TEST_F(ToolsTest, UnlearnAndExplainErrors) {
  const std::string a = MakeLog("a.log", 0, 50, 30);
  const std::string model = dir_.File("m.yaml");
  ASSERT_EQ(Exec(LEARN_EXE, a + " -o " + model + " --feature-model paper").status, 0);
  ToolRun run = Exec(UNLEARN_EXE, model + " --session 9 -o " + dir_.File("x.yaml"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("unlearn: error: " + model + ": no session 9 in the model (sessions: 1)"),
            std::string::npos)
      << run.err;
  // NEW cannot be written: an error naming it, and nothing reported as removed.
  run = Exec(UNLEARN_EXE, model + " --session 1 -o " + dir_.File("no/such/dir/x.yaml"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("no/such/dir/x.yaml:0: file: "), std::string::npos) << run.err;
  EXPECT_EQ(run.out.find("removed"), std::string::npos) << run.out;
  EXPECT_EQ(Exec(UNLEARN_EXE, model + " --session x -o " + dir_.File("x.yaml")).status, 2);
  EXPECT_EQ(Exec(UNLEARN_EXE, model + " --session 1").status, 2);  // no -o
  EXPECT_EQ(Exec(UNLEARN_EXE, model + " -o " + dir_.File("x.yaml")).status, 2);
  EXPECT_EQ(Exec(EXPLAIN_EXE, model + " --cell 180").status, 2);
  EXPECT_EQ(Exec(EXPLAIN_EXE, model + " --cell 7x").status, 2);
  EXPECT_EQ(Exec(EXPLAIN_EXE, model + " --scan 3").status, 2);
  run = Exec(EXPLAIN_EXE, model + " --log " + a + " --scan 99999");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("no record with scanIId: 99999"), std::string::npos) << run.err;
  run = Exec(EXPLAIN_EXE, model + " --cell 3");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("not taught"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace bayes_imitation
