// Scan log reader and writer: the spec's format and every error path.
#include "bayes_imitation/core/io/scan_log.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "bayes_imitation/core/features/paper_feature_model.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using namespace testing_util;  // FarScan, TempDir, ReadText, ...

// "scanI:" with `pairs` pairs "0 1000" (every reading 1000 mm).
std::string ScanLine(int pairs, const std::string& pair = "0 1000") {
  std::string line = "scanI:";
  for (int i = 0; i < pairs; ++i) line += " " + pair;
  return line + "\n";
}

// A good record of 5 lines: scanIId, time, velocities, robotGlobal, scanI.
std::string Record(int id, double trans = 100, double rot = -5) {
  return "scanIId: " + std::to_string(id) + "\ntime: " + std::to_string(0.1 * id) +
         "\nvelocities: " + std::to_string(trans) + " " + std::to_string(rot) +
         " 0\nrobotGlobal: 10 20 30.5\n" + ScanLine(161);
}

const std::string kHeader = "locationTypes: robot robotGlobal\n";

// Reads the whole file; returns the ScanLogError message ("" when none).
std::string ReadError(const std::string& path, ScanLogReaderOptions options = {}) {
  try {
    ScanLogReader reader(path, options);
    ScanLogRecord record;
    while (reader.Next(&record)) {
    }
  } catch (const ScanLogError& e) {
    return e.what();
  }
  return "";
}

class ScanLogTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const std::string path = dir_.File("log.txt");
    WriteText(path, text);
    return path;
  }
  TempDir dir_;
};

TEST_F(ScanLogTest, ReadsThePapersFigure5Record) {
  // Figure 5 of the paper: pairs like "-0 -1632 28 -1631".
  std::string scan = "scanI: -0 -1632 28 -1631";
  for (int i = 2; i < 161; ++i) scan += " 3 4";
  const std::string path = Write(kHeader +
                                 "scanIId: 1\ntime: 0.359\nvelocities: 0.00 0.00 0.00\n"
                                 "robotGlobal: 0 0 0.00\n" +
                                 scan + "\n");
  ScanLogReader reader(path);
  ScanLogRecord r;
  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.scan_id, 1);
  EXPECT_DOUBLE_EQ(r.time_s, 0.359);
  EXPECT_DOUBLE_EQ(r.scan.time_s, 0.359);
  EXPECT_EQ(r.trans_mm_s, 0.0);
  EXPECT_DOUBLE_EQ(r.scan.ranges_mm[0], 1632.0);
  EXPECT_DOUBLE_EQ(r.scan.ranges_mm[1], std::hypot(28.0, 1631.0));
  EXPECT_DOUBLE_EQ(r.scan.ranges_mm[2], 5.0);  // 3-4-5 triangle
  EXPECT_FALSE(reader.Next(&r));
  EXPECT_EQ(reader.records_read(), 1);
  EXPECT_EQ(reader.Bytes(), ReadText(path).size());
}

TEST_F(ScanLogTest, SkipsCommentsBlankLinesAndUnknownKeys) {
  const std::string path = Write("# a comment\n" + kHeader + "\n" + Record(1) +
                                 "odometerDistance: 12\n# more\n\n" + "future: x y\n" +
                                 Record(2, 250, 7.5));
  ScanLogReader reader(path);
  ScanLogRecord r;
  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.scan_id, 1);
  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.scan_id, 2);
  EXPECT_EQ(r.trans_mm_s, 250.0);
  EXPECT_EQ(r.rot_deg_s, 7.5);
  EXPECT_EQ(r.robot_global.x_mm, 10.0);
  EXPECT_EQ(r.robot_global.y_mm, 20.0);
  EXPECT_EQ(r.robot_global.theta_deg, 30.5);
  EXPECT_DOUBLE_EQ(r.scan.ranges_mm[160], 1000.0);
  EXPECT_FALSE(reader.Next(&r));
}

TEST_F(ScanLogTest, AcceptsCrLfLineEnds) {
  std::string text = kHeader + Record(3);
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  ScanLogReader reader(Write(crlf));
  ScanLogRecord r;
  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.scan_id, 3);
  EXPECT_DOUBLE_EQ(r.scan.ranges_mm[0], 1000.0);
}

// Line numbers: header is line 1, the record's lines are 2..6.
TEST_F(ScanLogTest, MissingFieldNamesFileLineAndField) {
  struct Case {
    const char* drop;
    const char* field;
  } cases[] = {{"time:", "time"},
               {"velocities:", "velocities"},
               {"robotGlobal:", "robotGlobal"},
               {"scanI:", "scanI"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field);
    std::string record = Record(1);
    const size_t at = record.find(std::string("\n") + c.drop);
    ASSERT_NE(at, std::string::npos);
    const size_t end = record.find('\n', at + 1);
    record.erase(at, end - at);
    const std::string path = Write(kHeader + record + Record(2));
    EXPECT_EQ(ReadError(path).rfind(path + ":2: " + c.field + ": missing", 0), 0u)
        << ReadError(path);
  }
}

TEST_F(ScanLogTest, WrongPairCount) {
  for (int pairs : {160, 162, 0}) {
    SCOPED_TRACE(pairs);
    std::string record = Record(1);
    record.replace(record.find("scanI:"), std::string::npos, ScanLine(pairs));
    const std::string path = Write(kHeader + record);
    const std::string error = ReadError(path);
    EXPECT_EQ(error.rfind(path + ":6: scanI: expected 161 XY pairs", 0), 0u) << error;
    EXPECT_NE(error.find("got " + std::to_string(2 * pairs) + " numbers"), std::string::npos);
  }
  // An odd number of values: 161 pairs minus one y.
  std::string record = Record(1);
  const std::string line = ScanLine(161);
  record.replace(record.find("scanI:"), std::string::npos, line.substr(0, line.size() - 6) + "\n");
  const std::string path = Write(kHeader + record);
  EXPECT_NE(ReadError(path).find(":6: scanI: expected 161 XY pairs (322 numbers), got 321"),
            std::string::npos)
      << ReadError(path);
}

TEST_F(ScanLogTest, NonNumericValues) {
  struct Case {
    std::string from, to;
    std::string expected;
  } cases[] = {
      {"scanIId: 1", "scanIId: one", ":2: scanIId: not an integer"},
      {"scanIId: 1", "scanIId: 1.5", ":2: scanIId: not an integer"},
      {"time: 0.100000", "time: abc", ":3: time: time is not a finite number: 'abc'"},
      {"time: 0.100000", "time: nan", ":3: time: time is not a finite number"},
      {"time: 0.100000", "time: 1 2", ":3: time: expected 1 numbers, got more"},
      {"velocities: 100.000000 -5.000000 0", "velocities: 100 x 0",
       ":4: velocities: rotation is not a finite number: 'x'"},
      {"velocities: 100.000000 -5.000000 0", "velocities: 100 1",
       ":4: velocities: expected 3 numbers, got 2"},
      {"robotGlobal: 10 20 30.5", "robotGlobal: 10 20 inf",
       ":5: robotGlobal: heading is not a finite number"},
      {"scanI: 0 1000 0 1000", "scanI: 0 1000 0 1e3x", ":6: scanI: pair 1 y is not a finite number"},
      {"scanI: 0 1000", "scanI: - 1000", ":6: scanI: pair 0 x is not a finite number: '-'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    std::string record = Record(1);
    const size_t at = record.find(c.from);
    ASSERT_NE(at, std::string::npos) << record;
    record.replace(at, c.from.size(), c.to);
    const std::string path = Write(kHeader + record);
    const std::string error = ReadError(path);
    EXPECT_EQ(error.rfind(path + c.expected, 0), 0u) << error;
  }
}

TEST_F(ScanLogTest, TruncatedFile) {
  // Cut in the middle of the scanI line of the second record (no newline).
  const std::string good = kHeader + Record(1);
  std::string second = Record(2);
  second = second.substr(0, second.size() - 300);
  const std::string path = Write(good + second);
  {
    ScanLogReader reader(path);
    ScanLogRecord r;
    ASSERT_TRUE(reader.Next(&r));
    EXPECT_EQ(r.scan_id, 1);
    try {
      reader.Next(&r);
      FAIL() << "no error";
    } catch (const ScanLogError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), 11);
      EXPECT_EQ(e.field(), "scanI");
      EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
    EXPECT_EQ(r.scan_id, 1);  // the bad record left the caller's record alone
  }
  // Cut after the time: line: the record misses fields.
  const std::string path2 = Write(good + "scanIId: 2\ntime: 0.2\n");
  EXPECT_EQ(ReadError(path2).rfind(path2 + ":7: velocities: missing", 0), 0u) << ReadError(path2);
}

TEST_F(ScanLogTest, EmptyFileAndNoRecords) {
  const std::string empty = Write("");
  EXPECT_EQ(ReadError(empty), empty + ":1: scanIId: empty file, no record");
  EXPECT_NE(ReadError(empty, {true}).find("empty file"), std::string::npos);
  const std::string comments = Write("# nothing\n" + kHeader);
  EXPECT_EQ(ReadError(comments).rfind(comments + ":2: scanIId: no record", 0), 0u);
  EXPECT_EQ(ReadError(dir_.File("missing.log")).rfind(dir_.File("missing.log") + ":0: file: cannot open", 0), 0u);
  EXPECT_NE(ReadError(dir_.path()).find("is a directory"), std::string::npos);
}

TEST_F(ScanLogTest, DuplicateFieldAndFieldOutsideRecord) {
  std::string record = Record(1);
  record.insert(record.find("velocities:"), "time: 3\n");
  std::string path = Write(kHeader + record);
  EXPECT_EQ(ReadError(path).rfind(path + ":4: time: appears twice", 0), 0u) << ReadError(path);
  path = Write(kHeader + "time: 1\n" + Record(1));
  EXPECT_EQ(ReadError(path).rfind(path + ":2: time: outside a record", 0), 0u) << ReadError(path);
  path = Write(kHeader + Record(1) + "garbage line\n");
  EXPECT_EQ(ReadError(path).rfind(path + ":7: line: not a 'key: value' line", 0), 0u);
}

TEST_F(ScanLogTest, SkipBadRecordsCountsAndKeepsNoPartialRecord) {
  std::string bad_pairs = Record(2, 999, 99);
  bad_pairs.replace(bad_pairs.find("scanI:"), std::string::npos, ScanLine(100));
  std::string bad_number = Record(4, 888, 88);
  bad_number.replace(bad_number.find("time: "), 6, "time: x");
  const std::string path =
      Write(kHeader + Record(1) + bad_pairs + Record(3) + bad_number + Record(5));
  // Without skipping: the first bad record throws.
  EXPECT_EQ(ReadError(path).rfind(path + ":11: scanI:", 0), 0u) << ReadError(path);

  ScanLogReader reader(path, ScanLogReaderOptions{true});
  ScanLogRecord r;
  std::vector<int64_t> ids;
  while (reader.Next(&r)) {
    ids.push_back(r.scan_id);
    EXPECT_EQ(r.trans_mm_s, 100.0);  // never a value of a bad record
  }
  EXPECT_EQ(ids, (std::vector<int64_t>{1, 3, 5}));
  EXPECT_EQ(reader.records_read(), 3);
  EXPECT_EQ(reader.bad_records_skipped(), 2);
  ASSERT_EQ(reader.bad_record_messages().size(), 2u);
  EXPECT_EQ(reader.bad_record_messages()[0].rfind(path + ":11: scanI:", 0), 0u);
  EXPECT_EQ(reader.bad_record_messages()[1].rfind(path + ":18: time:", 0), 0u);
}

// Memory stays bounded: an endless line is refused, and only the first
// kMaxKeptBadRecordMessages messages are kept while all are counted.
TEST_F(ScanLogTest, BoundedMemoryOnGarbage) {
  std::string path = Write(kHeader + Record(1) + "junk: " + std::string(3 << 20, 'x') + "\n");
  EXPECT_EQ(ReadError(path).rfind(path + ":7: line: longer than", 0), 0u) << ReadError(path).substr(0, 200);
  EXPECT_EQ(ReadError(path, {true}).rfind(path + ":7: line: longer than", 0), 0u);
  std::string text = kHeader;
  const int bad = static_cast<int>(ScanLogReader::kMaxKeptBadRecordMessages) + 500;
  for (int i = 0; i < bad; ++i) text += "scanIId: " + std::to_string(i) + "\n";
  text += Record(9999);
  path = Write(text);
  ScanLogReader reader(path, ScanLogReaderOptions{true});
  ScanLogRecord r;
  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.scan_id, 9999);
  EXPECT_FALSE(reader.Next(&r));
  EXPECT_EQ(reader.bad_records_skipped(), bad);
  EXPECT_EQ(reader.bad_record_messages().size(), ScanLogReader::kMaxKeptBadRecordMessages);
  EXPECT_EQ(reader.bad_record_messages()[0], path + ":2: time: missing in the record starting at line 2");
}

TEST_F(ScanLogTest, WriterReaderRoundTrip) {
  const std::string path = dir_.File("out.log");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ScanLogRecord in;
  in.scan_id = 42;
  in.time_s = 0.1 + 0.2;  // not representable in few digits
  in.trans_mm_s = 1.0 / 3.0;
  in.rot_deg_s = -12.25;
  in.robot_global = Pose2D{-1.5, 2e6, 359.9};
  in.scan = FarScan({{80, 250}, {0, 700}, {10, nan}, {20, 5.0}, {30, 1e9},
                     {40, std::numeric_limits<double>::infinity()}});
  {
    ScanLogWriter writer(path);
    writer.Write(in);
    // Flushed after each record: a reader sees it while the writer is open.
    ScanLogReader reader(path);
    ScanLogRecord out;
    ASSERT_TRUE(reader.Next(&out));
    EXPECT_EQ(out.scan_id, 42);
    EXPECT_EQ(out.time_s, in.time_s);  // bit-exact
    EXPECT_EQ(out.trans_mm_s, in.trans_mm_s);
    EXPECT_EQ(out.rot_deg_s, in.rot_deg_s);
    EXPECT_EQ(out.robot_global.y_mm, 2e6);
    EXPECT_EQ(out.scan.ranges_mm[80], 250.0);            // straight ahead: (250, 0)
    EXPECT_GE(out.scan.ranges_mm[0], 700.0);             // integer XY: in [r, r + 1)
    EXPECT_LT(out.scan.ranges_mm[0], 701.0);
    EXPECT_LT(out.scan.ranges_mm[10], 20.0);             // invalid stays invalid ("0 0")
    EXPECT_LT(out.scan.ranges_mm[20], 20.0);
    EXPECT_GE(out.scan.ranges_mm[30], 3995.0);           // above range -> 3995 (or just beyond)
    EXPECT_LT(out.scan.ranges_mm[30], 3996.0);
    EXPECT_GE(out.scan.ranges_mm[40], 3995.0);           // +inf -> 3995
    EXPECT_LT(out.scan.ranges_mm[40], 3996.0);
    writer.Write(in);
  }
  const std::string text = ReadText(path);
  EXPECT_EQ(text.rfind("locationTypes: robot robotGlobal\nscanIId: 42\n", 0), 0u);
  EXPECT_EQ(text.find("locationTypes", 1), std::string::npos);  // header once
  EXPECT_THROW(ScanLogWriter(dir_.File("no/such/dir.log")), std::runtime_error);
}

// runTime: (the recording runtime's run clock) is written only when the
// record has one, reads back bit for bit, and a log without it reads as
// before; a negative or repeated one is an error naming the line.
TEST_F(ScanLogTest, RunTimeIsOptional) {
  const std::string path = dir_.File("run_time.log");
  ScanLogRecord in;
  in.scan_id = 1;
  in.time_s = 12.5;
  in.run_time_s = 0.1 + 0.2;
  in.scan = FarScan();
  {
    ScanLogWriter writer(path);
    writer.Write(in);
    in.scan_id = 2;
    in.run_time_s.reset();
    writer.Write(in);
  }
  const std::string text = ReadText(path);
  EXPECT_NE(text.find("scanIId: 1\ntime: 12.5\nrunTime: 0.30000000000000004\nvelocities:"), std::string::npos) << text;
  EXPECT_NE(text.find("scanIId: 2\ntime: 12.5\nvelocities:"), std::string::npos);
  ScanLogReader reader(path);
  ScanLogRecord out;
  ASSERT_TRUE(reader.Next(&out));
  ASSERT_TRUE(out.run_time_s);
  EXPECT_EQ(*out.run_time_s, 0.1 + 0.2);
  ASSERT_TRUE(reader.Next(&out));
  EXPECT_FALSE(out.run_time_s);
  std::string bad = text;
  bad.replace(bad.find("runTime: 0.3"), 12, "runTime: -0.3");
  EXPECT_NE(ReadError(Write(bad)).find(":4: runTime: negative"), std::string::npos) << ReadError(Write(bad));
  bad = text;
  bad.insert(bad.find("velocities:"), "runTime: 1\n");
  EXPECT_NE(ReadError(Write(bad)).find(":5: runTime: appears twice"), std::string::npos) << ReadError(Write(bad));
}

// Every integer reading at every beam reads back in [r, r + 1) with the same
// Distance: checked against lround(min(r, 600) / 100) computed here.
TEST_F(ScanLogTest, IntegerReadingsKeepTheirDistance) {
  const std::string path = dir_.File("sweep.log");
  const int kFirst = 20, kLast = 3995;
  {
    ScanLogWriter writer(path);
    for (int r = kFirst; r <= kLast; ++r) {
      ScanLogRecord record;
      record.scan_id = r;
      record.scan.ranges_mm.fill(static_cast<double>(r));
      writer.Write(record);
    }
  }
  ScanLogReader reader(path);
  ScanLogRecord record;
  int checked = 0;
  while (reader.Next(&record)) {
    const double r = static_cast<double>(record.scan_id);
    const long expected_d = std::max(1L, std::lround(std::min(r, 600.0) / 100.0));
    for (int i = 0; i < kScanBeams; ++i) {
      const double back = record.scan.ranges_mm[static_cast<size_t>(i)];
      ASSERT_GE(back, r) << "r " << r << " beam " << i;
      ASSERT_LT(back, r + 1.0) << "r " << r << " beam " << i;
      ASSERT_EQ(PaperFeatureModel::DistanceOf(std::min(back, 3995.0)), expected_d)
          << "r " << r << " beam " << i;
    }
    ++checked;
  }
  EXPECT_EQ(checked, kLast - kFirst + 1);
}

// Every worked example keeps its cell through writing and reading.
TEST_F(ScanLogTest, WorkedExamplesKeepTheirCell) {
  const Scan scans[] = {FarScan(), FarScan({{80, 250}}), FarScan({{0, 700}, {160, 450}}),
                        FarScan({{26, 300}, {27, 310}}), FarScan({{79, 120}, {80, 580}}),
                        FarScan({{100, 30}}), FarScan({{50, 10}})};
  const int cells[] = {150, 75, 145, 60, 12, 15, 150};
  const std::string path = dir_.File("examples.log");
  {
    ScanLogWriter writer(path);
    int id = 0;
    for (const Scan& scan : scans) {
      ScanLogRecord r;
      r.scan_id = id++;
      r.scan = scan;
      writer.Write(r);
    }
  }
  ScanLogReader reader(path);
  const PaperFeatureModel model;
  ScanLogRecord r;
  for (int cell : cells) {
    ASSERT_TRUE(reader.Next(&r));
    EXPECT_EQ(model.Cell(r.scan), cell) << "record " << r.scan_id;
  }
  EXPECT_FALSE(reader.Next(&r));
}

}  // namespace
}  // namespace bayes_imitation
