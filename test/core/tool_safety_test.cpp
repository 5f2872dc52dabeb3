// Issue 15 against the tools as a hostile user runs them: learn never
// destroys its input, refuses outputs that are not regular files, reports
// write failures with the path, leaves no temporary behind on SIGINT/SIGTERM,
// and no tool writes (exit 0) a model it refuses to load.
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/explain/explain.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/learning/welford.h"
#include "tool_test_fixture.h"

#ifndef LEARN_EXE
#error "LEARN_EXE, INSPECT_EXE, MERGE_EXE, EXPLAIN_EXE must be defined"
#endif

namespace bayes_imitation {
namespace {

using namespace testing_util;  // FarScan, TempDir, ReadText, ...

class ToolSafetyTest : public ToolTest {
 protected:
  std::string MakeLog(const std::string& name, int count, double trans_mm_s = 300.0) {
    const std::string path = dir_.File(name);
    ScanLogWriter writer(path);
    const Scan scans[] = {FarScan(), FarScan({{80, 250}}), FarScan({{0, 700}, {160, 450}})};
    for (int i = 0; i < count; ++i) {
      writer.Write(testing_util::MakeRecord(i, 0.1 * i, scans[i % 3], trans_mm_s + i % 7, 2.0 * (i % 5)));
    }
    return path;
  }

  std::vector<std::string> Temporaries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir_.path())) {
      const std::string name = entry.path().filename().string();
      if (name.find(".tmp.") != std::string::npos) names.push_back(name);
    }
    return names;
  }
};

// --- item 2: learn never destroys its input --------------------------------

TEST_F(ToolSafetyTest, LearnRefusesToWriteOverItsOwnLog) {
  const std::string log = MakeLog("in.log", 30);
  const std::string before = ReadText(log);
  const std::string other_name = dir_.path() + "/./in.log";  // another spelling
  ASSERT_EQ(::link(log.c_str(), dir_.File("hard.log").c_str()), 0);
  for (const std::string& output : {log, other_name, dir_.File("hard.log")}) {
    const ToolRun run = Shell(std::string(LEARN_EXE) + " " + log + " -o " + output);
    EXPECT_EQ(run.status, 1) << output;
    EXPECT_NE(run.err.find(output + ": the output -o is the input " + log), std::string::npos) << run.err;
  }
  EXPECT_EQ(ReadText(log), before);
}

TEST_F(ToolSafetyTest, OutputThatIsADirectoryOrDeviceIsRefused) {
  const std::string log = MakeLog("in.log", 30);
  std::filesystem::create_directory(dir_.File("adir"));
  ToolRun run = Shell(std::string(LEARN_EXE) + " " + log + " -o " + dir_.File("adir"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(dir_.File("adir") + ":0: file: is a directory, not a model file: refusing to replace it"),
            std::string::npos)
      << run.err;
  EXPECT_TRUE(std::filesystem::is_directory(dir_.File("adir")));

  // A link to /dev/null: replacing it would replace /dev/null as root.
  std::filesystem::create_symlink("/dev/null", dir_.File("null_link"));
  run = Shell(std::string(LEARN_EXE) + " " + log + " -o " + dir_.File("null_link"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("is a device, not a model file"), std::string::npos) << run.err;
  struct stat info;
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));

  // The issue's own reproduction: `mknod x c 1 3` (needs root).
  const std::string node = dir_.File("x");
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    run = Shell(std::string(LEARN_EXE) + " " + log + " -o " + node);
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.err.find(node + ":0: file: is a device"), std::string::npos) << run.err;
    ASSERT_EQ(::lstat(node.c_str(), &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode)) << "the device node was replaced";
  }
  EXPECT_TRUE(Temporaries().empty());
}

// A full disk (here: a file size limit, which fails write() with EFBIG as a
// full disk fails it with ENOSPC) is an error naming the model, exit 1, and
// leaves neither the model nor a temporary.
TEST_F(ToolSafetyTest, WriteFailureIsReportedWithThePath) {
  const std::string log = MakeLog("in.log", 60);
  const std::string model = dir_.File("out.model");
  const ToolRun run = Shell("trap '' XFSZ; ulimit -f 1; exec " + std::string(LEARN_EXE) + " " + log + " -o " +
                            model + " --feature-model paper");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find("learn: error: " + model + ":0: file: write: File too large"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(model));
  EXPECT_TRUE(Temporaries().empty());
}

// SIGTERM or SIGINT at any moment of a save leaves the old model or the new
// one, and no temporary file (the issue saw one left 30 times of 30).
TEST_F(ToolSafetyTest, SignalDuringSaveLeavesNoTemporary) {
  Model model = Model::Named("paper");
  model.has_provenance = false;
  for (int c = 0; c < model.table.CellCount(); ++c) {
    for (int i = 0; i < 5; ++i) {
      model.table.Mutable(c).translation_mm_s.Add(100.0 + c + i * 0.37);
      model.table.Mutable(c).rotation_deg_s.Add(-3.0 + i);
    }
  }
  const std::string path = dir_.File("saved.model");
  SaveModel(path, model);
  std::mt19937 rng(15);
  for (int attempt = 0; attempt < 20; ++attempt) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (;;) SaveModel(path, model);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(2000 + rng() % 20000));
    ::kill(child, attempt % 2 ? SIGINT : SIGTERM);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_TRUE(Temporaries().empty()) << "attempt " << attempt << ": " << Temporaries().front();
    EXPECT_NO_THROW(LoadModel(path));
  }
}

// SIGKILL cannot be caught: the next save removes what a dead process left,
// and keeps the temporaries of live ones.
TEST_F(ToolSafetyTest, StaleTemporaryOfADeadProcessIsRemoved) {
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string model = dir_.File("out.model");
  const std::string stale = model + ".tmp." + std::to_string(dead) + ".AbC123";
  const std::string live = model + ".tmp." + std::to_string(::getppid()) + ".XyZ789";
  const std::string unrelated = dir_.File("other.model.tmp." + std::to_string(dead) + ".AbC123");
  for (const std::string& path : {stale, live, unrelated}) WriteText(path, "partial");
  const ToolRun run = Shell(std::string(LEARN_EXE) + " " + MakeLog("in.log", 30) + " -o " + model);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(unrelated));
}

// --- item 5: resources do not grow with the inputs -------------------------

// learn held every log open at once (with a 1 MiB buffer each) and failed
// near the 1020th: 1000 logs under a limit of 200 open files must work.
TEST_F(ToolSafetyTest, LearnStreamsAThousandLogsOneAtATime) {
  std::string args;
  for (int i = 0; i < 1000; ++i) args += " " + MakeLog("l" + std::to_string(i) + ".log", 2);
  const ToolRun run = Shell("ulimit -n 200; exec " + std::string(LEARN_EXE) + args + " -o " + dir_.File("m.model") +
                            " --feature-model paper");
  ASSERT_EQ(run.status, 0) << run.err.substr(0, 2000);
  EXPECT_NE(run.out.find("inputs:  1000 file(s)"), std::string::npos) << run.out.substr(0, 500);
  EXPECT_NE(run.out.find("records: 2000 read"), std::string::npos);
  EXPECT_EQ(LoadModel(dir_.File("m.model")).inputs.size(), 1000u);
}

// --- item 3: no tool writes a model it refuses to load ---------------------

TEST_F(ToolSafetyTest, HugeVelocityIsABadRecordNamedByLineAndField) {
  const std::string log = MakeLog("huge.log", 5, 1e200);
  ToolRun run = Shell(std::string(LEARN_EXE) + " " + log + " -o " + dir_.File("m.model"));
  EXPECT_EQ(run.status, 1);
  // The first record's velocities: line is line 4 (scanIId, time, velocities
  // after the header comment lines the writer puts first).
  EXPECT_NE(run.err.find(log + ":"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(": velocities: translation 1e+200 mm/s is beyond any robot (|translation| <= 10000 mm/s)"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.File("m.model")));

  // Rotation likewise; and 10 m/s itself is a sample.
  ScanLogReader reader(log);
  ScanLogRecord record;
  EXPECT_THROW(reader.Next(&record), ScanLogError);
  EXPECT_EQ(VelocityProblem(kMaxRecordTranslationMmS, -kMaxRecordRotationDegS), "");
  EXPECT_EQ(VelocityProblem(0.0, 3601.0), "rotation 3601 deg/s is beyond any robot (|rotation| <= 3600 deg/s)");
  EXPECT_NE(VelocityProblem(std::nan(""), 0.0), "");
}

TEST_F(ToolSafetyTest, SkippingBadRecordsOfPureGarbageIsAnError) {
  WriteText(dir_.File("garbage.log"), "this is not a log\nscanIId: x\n\x01\x02\x03\nmore garbage\n");
  const ToolRun run = Shell(std::string(LEARN_EXE) + " " + dir_.File("garbage.log") + " -o " + dir_.File("m.model") +
                            " --skip-bad-records");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find(dir_.File("garbage.log") + ":4: scanIId: no good record in the file (2 bad records skipped"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.File("m.model")));
}

// A model whose moments would not load is never written.
TEST(ModelWriterTest, RefusesToWriteWhatTheLoaderRejects) {
  TempDir dir;
  Model model = Model::Named("paper");
  model.table.Mutable(3).translation_mm_s = Welford::FromMoments(2, 1e200, 0.0);
  model.table.Mutable(3).rotation_deg_s = Welford::FromMoments(2, 0.0, 0.0);
  try {
    SaveModel(dir.File("m.model"), model);
    FAIL() << "expected ModelFileError";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("not written: the model would not load: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(":25: cells[3].translation.mean: 9.9999999999999997e+199 is beyond any robot (|mean| <= 10000)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.File("m.model")));
}

TEST(WelfordOverflowTest, MergeThatWouldOverflowTheCountThrowsAndKeepsTheAccumulator) {
  Welford a = Welford::FromMoments(INT64_MAX - 1, 5.0, 10.0);
  const Welford b = Welford::FromMoments(3, 7.0, 1.0);
  EXPECT_THROW(a.Merge(b), std::overflow_error);
  EXPECT_EQ(a.n(), INT64_MAX - 1);
  EXPECT_EQ(a.mean(), 5.0);
}

// Writes a paper model (version 2, no provenance) with cell 0 = (n, mean, m2).
std::string PaperModelText(const std::string& n, const std::string& mean, const std::string& m2) {
  std::string text =
      "format_version: 2\n"
      "feature_model: {name: paper, cell_count: 180, parameters: {beams: 161, first_beam_deg: -80, "
      "beam_step_deg: 1, min_valid_range_mm: 20, max_range_mm: 3995, cones: 6, distances: 6, angles: 30, "
      "distance_clip_mm: 600}}\n"
      "units: {translation: mm/s, rotation: deg/s}\n"
      "inputs: []\n"
      "cells:\n";
  text += "  - {cell: 0, translation: {n: " + n + ", mean: " + mean + ", m2: " + m2 +
          "}, rotation: {n: " + n + ", mean: 0, m2: 0}}\n";
  for (int c = 1; c < 180; ++c) {
    text += "  - {cell: " + std::to_string(c) +
            ", translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}\n";
  }
  return text;
}

TEST_F(ToolSafetyTest, LoaderBoundsCountsMeansAndM2) {
  struct Case {
    std::string n, mean, m2, expected;
  };
  const std::vector<Case> cases = {
      {"9223372036854775806", "1", "0", ":6: cells[0].translation.n: 9223372036854775806 samples, more than 1000000000000"},
      {"2", "1e300", "0", ":6: cells[0].translation.mean: 1e300 is beyond any robot (|mean| <= 10000)"},
      {"2", "1", "1e300", ":6: cells[0].translation.m2: 1e300 is more than n * 10000^2"},
  };
  for (const Case& c : cases) {
    WriteText(dir_.File("m.model"), PaperModelText(c.n, c.mean, c.m2));
    try {
      LoadModel(dir_.File("m.model"));
      ADD_FAILURE() << "loaded n " << c.n;
    } catch (const ModelFileError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
  WriteText(dir_.File("ok.model"), PaperModelText("1000000000000", "-10000", "1e20"));
  EXPECT_NO_THROW(LoadModel(dir_.File("ok.model")));
}

// merge of two models each at the sample limit: the sum is beyond it, so
// merge exits 1 and writes nothing (before: n overflowed, `n: -2`).
TEST_F(ToolSafetyTest, MergeBeyondTheSampleLimitWritesNothing) {
  WriteText(dir_.File("a.model"), PaperModelText("1000000000000", "9999", "0"));
  WriteText(dir_.File("b.model"), PaperModelText("1000000000000", "-9999", "0"));
  const ToolRun run = Shell(std::string(MERGE_EXE) + " " + dir_.File("a.model") + " " + dir_.File("b.model") +
                            " -o " + dir_.File("ab.model"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("not written: the model would not load: "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("cells[0].translation.n: 2000000000000 samples, more than 1000000000000"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.File("ab.model")));
}

// learn --add and merge at the session-id limit: a clear error, the model
// as it was (before: a next_session the loader calls too large).
TEST_F(ToolSafetyTest, SessionIdLimitIsAClearError) {
  const std::string model = dir_.File("m.model");
  ASSERT_EQ(Shell(std::string(LEARN_EXE) + " " + MakeLog("in.log", 30) + " -o " + model).status, 0);
  std::string text = ReadText(model);
  const auto replace = [&text](const std::string& from, const std::string& to) {
    size_t at = 0;
    while ((at = text.find(from, at)) != std::string::npos) {
      text.replace(at, from.size(), to);
      at += to.size();
    }
  };
  replace("next_session: 2", "next_session: 1000000000");
  replace("session: 1,", "session: 999999999,");
  replace("session: 1\n", "session: 999999999\n");
  WriteText(model, text);
  ASSERT_NO_THROW(LoadModel(model)) << text.substr(0, 2000);
  ToolRun run = Shell(std::string(LEARN_EXE) + " --add " + dir_.File("in.log") + " -o " + model);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("the model already has session 999999999: session ids end at 999999999"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(ReadText(model), text);
  run = Shell(std::string(MERGE_EXE) + " " + model + " " + model + " -o " + dir_.File("mm.model"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("the merged model would need session ids up to 1999999998: they end at 999999999"),
            std::string::npos)
      << run.err;
}

// Model files are YAML without aliases (a model never needs one: a 1.2 MB
// file of aliases merged into 50 MB) or duplicate keys, and bounded in size.
TEST_F(ToolSafetyTest, ModelFileAliasesAndDuplicateKeysAreRefused) {
  std::string text = PaperModelText("2", "1", "0");
  const std::string with_alias = text.replace(text.find("{n: 2, mean: 0, m2: 0}"), 22, "&r {n: 2, mean: 0, m2: 0}") +
                                 "  - {cell: 180, translation: *r, rotation: *r}\n";
  WriteText(dir_.File("alias.model"), with_alias);
  try {
    LoadModel(dir_.File("alias.model"));
    ADD_FAILURE() << "an alias loaded";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(":6: yaml: an anchor"), std::string::npos) << e.what();
  }
  WriteText(dir_.File("dup.model"), "format_version: 2\nformat_version: 3\n");
  try {
    LoadModel(dir_.File("dup.model"));
    ADD_FAILURE() << "a duplicate key loaded";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: yaml: duplicate key 'format_version'"), std::string::npos) << e.what();
  }
}

// UBSan flagged explain's h:mm:ss of a 1e308 s time (a cast to an integer).
TEST(FormatClockTest, HugeTimesAreNotCastToAnInteger) {
  EXPECT_EQ(FormatClock(1e308), "1e+308 s");
  EXPECT_EQ(FormatClock(1e15), "1e+15 s");
  EXPECT_EQ(FormatClock(999999999999999.0), "277777777777:46:39");
}

}  // namespace
}  // namespace bayes_imitation
