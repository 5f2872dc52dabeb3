// The learn, inspect, cells and merge executables: exit codes, messages,
// exact CSV headers, and merge == learning on the concatenated logs.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/model_file.h"
#include "bayes_imitation/core/scan_log.h"
#include "core_test_util.h"

#ifndef LEARN_EXE
#error "LEARN_EXE, INSPECT_EXE, CELLS_EXE, MERGE_EXE must be defined by the build"
#endif

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::ReadText;
using testing_util::TempDir;
using testing_util::WriteText;

struct ToolRun {
  int status;
  std::string out, err;
};

class ToolsTest : public ::testing::Test {
 protected:
  ToolRun Exec(const std::string& exe, const std::string& args) {
    const std::string err_path = dir_.File("stderr.txt");
    const std::string command = std::string(exe) + " " + args + " 2>" + err_path;
    ToolRun run;
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) run.out.append(buffer, n);
    const int status = ::pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.err = ReadText(err_path);
    return run;
  }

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

  TempDir dir_;
};

TEST_F(ToolsTest, HelpExitsZero) {
  for (const char* exe : {LEARN_EXE, INSPECT_EXE, CELLS_EXE, MERGE_EXE}) {
    const ToolRun run = Exec(exe, "--help");
    EXPECT_EQ(run.status, 0) << exe;
    EXPECT_EQ(run.out.rfind("Usage: ", 0), 0u) << run.out;
    EXPECT_EQ(Exec(exe, "-h").status, 0);
  }
}

TEST_F(ToolsTest, UsageErrorsExitTwo) {
  ToolRun run = Exec(LEARN_EXE, "");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("learn: error: missing LOG"), std::string::npos) << run.err;
  run = Exec(LEARN_EXE, MakeLog("a.log", 0, 3, 1));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("missing -o MODEL"), std::string::npos) << run.err;
  run = Exec(LEARN_EXE, dir_.File("a.log") + " -o m.yaml --feature-model fancy");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown feature model 'fancy'"), std::string::npos);
  run = Exec(INSPECT_EXE, "--bogus");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown option --bogus"), std::string::npos);
  EXPECT_EQ(Exec(INSPECT_EXE, "a b").status, 2);
  EXPECT_EQ(Exec(MERGE_EXE, "x.yaml").status, 2);  // no -o
  EXPECT_EQ(Exec(CELLS_EXE, "").status, 2);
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
  ToolRun run = Exec(LEARN_EXE, bad + " -o " + model);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("learn: error: " + bad + ":14: velocities: "), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::ifstream(model).good());  // nothing written

  run = Exec(LEARN_EXE, bad + " -o " + model + " --skip-bad-records");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("skipped bad record: " + bad + ":14: velocities:"), std::string::npos);
  EXPECT_NE(run.out.find("4 read"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("1 bad records"), std::string::npos) << run.out;
  const Model loaded = LoadModel(model);
  ASSERT_EQ(loaded.inputs.size(), 1u);
  EXPECT_EQ(loaded.inputs[0].records, 4);
  EXPECT_EQ(loaded.inputs[0].skipped_bad, 1);
  EXPECT_EQ(loaded.inputs[0].bytes, text.size());

  run = Exec(LEARN_EXE, dir_.File("missing.log") + " -o " + model);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(dir_.File("missing.log") + ":0: file: cannot open"), std::string::npos);
}

// merge(learn(A), learn(B)) == learn(A + B): same n, mean and M2 up to
// rounding; learn A B (two inputs) is the very same computation as A + B.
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
  ASSERT_EQ(Exec(LEARN_EXE, a + " -o " + m("a.yaml")).status, 0);
  ASSERT_EQ(Exec(LEARN_EXE, b + " -o " + m("b.yaml")).status, 0);
  ASSERT_EQ(Exec(LEARN_EXE, ab + " -o " + m("ab.yaml")).status, 0);
  ASSERT_EQ(Exec(LEARN_EXE, a + " " + b + " -o " + m("a_b.yaml")).status, 0);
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
      EXPECT_EQ(z[k]->n(), y[k]->n());
      EXPECT_EQ(z[k]->mean(), y[k]->mean());  // same sequence of Add()s: bit-exact
      EXPECT_EQ(z[k]->m2(), y[k]->m2());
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
  ToolRun run = Exec(LEARN_EXE, small + " -o " + dir_.File("s.yaml"));
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.err, "");
  const std::string big = MakeLog("big.log", 0, 10000, 9);  // about 19 MB
  run = Exec(LEARN_EXE, big + " -o " + dir_.File("b.yaml"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("learn: " + big + ": 10% ("), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("learn: " + big + ": 90% ("), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("10000 read"), std::string::npos) << run.out;
}

TEST_F(ToolsTest, InspectCsvIsExact) {
  const std::string log = MakeLog("a.log", 0, 400, 5);
  const std::string model = dir_.File("m.yaml");
  ASSERT_EQ(Exec(LEARN_EXE, log + " -o " + model).status, 0);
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
  const ToolRun run = Exec(CELLS_EXE, log + " --csv");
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
  const ToolRun readable = Exec(CELLS_EXE, log);
  EXPECT_EQ(readable.status, 0);
  EXPECT_NE(readable.out.find("scan 99: no cell"), std::string::npos) << readable.out;
}

}  // namespace
}  // namespace bayes_imitation
