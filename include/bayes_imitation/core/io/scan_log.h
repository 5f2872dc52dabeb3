#ifndef BAYES_IMITATION_CORE_IO_SCAN_LOG_H_
#define BAYES_IMITATION_CORE_IO_SCAN_LOG_H_

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bayes_imitation/core/io/file_line_error.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/learning/record_source.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// One record of an ARIA-style scan log (docs/models.md, "Scan log
// format"): the scan and the operator's velocities at that moment.
struct ScanLogRecord {
  int64_t scan_id = 0;      // scanIId:
  double time_s = 0.0;      // time: seconds since the start of the log
  // runTime: seconds since the run began on the recording runtime's own
  // clock (RunClock over every scan, also those the log leaves out, so an
  // operator's takeover does not restart it); absent in logs of other
  // recorders, where a gap in time: starts a run (LogContext).
  std::optional<double> run_time_s;
  double trans_mm_s = 0.0;  // velocities: translation, mm/s
  double rot_deg_s = 0.0;   // velocities: rotation, deg/s, counter-clockwise positive
  double vertical = 0.0;    // velocities: third value (always 0 on a P3DX)
  Pose2D robot_global;      // robotGlobal: odometry, for plots only
  Scan scan;                // scanI: ranges_mm[i] = hypot(x_i, y_i); scan.time_s = time_s
};

// Physical bounds of a record's velocities: no robot this software drives
// comes near them (a P3-DX: 2.2 m/s, 500 deg/s), so a record beyond them is
// a bad record, not a sample. They also keep every sum of squares in a model
// finite (model files are checked against them on load).
constexpr double kMaxRecordTranslationMmS = 10000.0;  // 10 m/s
constexpr double kMaxRecordRotationDegS = 3600.0;     // 10 turns/s

// Why a record's velocities are no sample ("" when they are): not finite, or
// beyond the bounds above. Names the velocity and its value.
std::string VelocityProblem(double trans_mm_s, double rot_deg_s);

// A malformed log. what() is "FILE:LINE: FIELD: message" (LINE is 1-based).
class ScanLogError : public FileLineError {
 public:
  using FileLineError::FileLineError;
};

struct ScanLogReaderOptions {
  // When true a bad record is dropped, counted and its message kept (see
  // bad_record_messages()) instead of throwing; the reader resumes at the next
  // scanIId: line. A file that cannot be opened or has no good record still throws.
  bool skip_bad_records = false;
};

// Streaming reader of a scan log: one record in memory at a time, whatever the
// file size. A record starts at its scanIId: line and must contain exactly one
// each of time:, velocities:, robotGlobal: and scanI: (161 XY pairs) before
// the next scanIId: line or the end of the file. `#` comment lines, blank
// lines, locationTypes: and unknown keys are skipped. No part of a bad record
// is ever returned.
class ScanLogReader : public RecordSourceInterface {
 public:
  // A longer line is an error, even when skipping bad records (a scanI:
  // line is about 2 KB): memory stays bounded for a file that is not a log.
  static constexpr size_t kMaxLineBytes = 1 << 20;
  // bad_record_messages() keeps the first ones; bad_records_skipped() counts all.
  static constexpr size_t kMaxKeptBadRecordMessages = 1000;

  // Throws ScanLogError when the file cannot be opened.
  explicit ScanLogReader(const std::string& path, ScanLogReaderOptions options = {});

  // Reads the next good record; false at the end of the file. Throws
  // ScanLogError on a bad record (unless skipping) and on a file without any
  // record (empty or only comments).
  bool Next(ScanLogRecord* record) override;

  std::string Description() const override { return path_; }
  uint64_t Bytes() const override { return bytes_; }
  uint64_t BytesRead() const override { return bytes_read_; }
  // Good records returned so far.
  int64_t records_read() const override { return records_read_; }
  int64_t bad_records_skipped() const override { return bad_records_skipped_; }
  // "FILE:LINE: FIELD: message" of the first kMaxKeptBadRecordMessages
  // skipped records, in file order.
  const std::vector<std::string>& bad_record_messages() const override {
    return bad_record_messages_;
  }

 private:
  bool ReadLine();
  bool ParseRecord(ScanLogRecord* record);
  void SkipBadRecord(const std::string& message);

  std::string path_;
  ScanLogReaderOptions options_;
  std::ifstream in_;
  uint64_t bytes_ = 0;
  uint64_t bytes_read_ = 0;
  std::vector<char> line_buffer_;
  std::string line_;
  int64_t line_number_ = 0;
  bool have_pending_line_ = false;  // line_ holds a scanIId: line not yet consumed
  bool eof_ = false;
  bool last_line_unterminated_ = false;  // the last line read had no newline
  int64_t records_read_ = 0;
  int64_t bad_records_skipped_ = 0;
  std::vector<std::string> bad_record_messages_;
};

// Writes scan logs the reader (and the paper's tools) read. Each reading
// becomes an integer XY pair in mm at its beam angle; an invalid reading
// (below 20 mm, NaN, -inf) is written "0 0" and a reading above 3995 (or
// +inf) as 3995, so the reader sees the same validity. Of the integer points
// around the beam's end point the writer takes the one at or just beyond the
// reading, so a reading reads back in [r, r + 1) mm: 3995 stays 3995 and the
// Distance of integer readings is kept; exact ties between readings of
// different cones may not survive. Other numbers are written in the shortest
// form that reads back to the same double.
class ScanLogWriter {
 public:
  // Creates (truncates) the file; throws std::runtime_error naming the path
  // when it cannot be opened.
  explicit ScanLogWriter(const std::string& path);
  ~ScanLogWriter();
  ScanLogWriter(const ScanLogWriter&) = delete;
  ScanLogWriter& operator=(const ScanLogWriter&) = delete;

  // Writes the locationTypes: header before the first record, then the
  // record, and flushes it so a crash loses at most the record being written.
  // Throws std::runtime_error on a write error.
  void Write(const ScanLogRecord& record);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  bool header_written_ = false;
  std::string buffer_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_IO_SCAN_LOG_H_
