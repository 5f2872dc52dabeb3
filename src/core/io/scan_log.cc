#include "bayes_imitation/core/io/scan_log.h"

#include <array>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>
#include <utility>

#include "bayes_imitation/core/features/reading.h"

namespace bayes_imitation {
namespace {

constexpr const char* kLocationTypes = "locationTypes";
constexpr const char* kScanId = "scanIId";
constexpr const char* kTime = "time";
constexpr const char* kVelocities = "velocities";
constexpr const char* kRobotGlobal = "robotGlobal";
constexpr const char* kRunTime = "runTime";
constexpr const char* kScanI = "scanI";
constexpr int kScanNumbers = 2 * kScanBeams;

// Thrown inside the reader; turned into a ScanLogError with file and line.
struct FieldError {
  int64_t line;
  std::string field;
  std::string message;
};

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Splits "key: value" into key and value; false for a line without ':'.
bool SplitKey(const std::string& line, std::string_view* key, std::string_view* value) {
  const size_t colon = line.find(':');
  if (colon == std::string::npos) return false;
  std::string_view view(line);
  size_t begin = 0;
  while (begin < colon && IsSpace(view[begin])) ++begin;
  *key = view.substr(begin, colon - begin);
  *value = view.substr(colon + 1);
  return true;
}

// The log's numbers are parsed by hand with std::from_chars: parse + learn
// must reach 200 k records/s (322 numbers each), which iostreams or strtod
// with locale handling cannot. Tokens are separated by spaces or tabs.
class NumberScanner {
 public:
  explicit NumberScanner(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}

  // Next token, empty at the end of the text.
  std::string_view Token() {
    while (p_ < end_ && IsSpace(*p_)) ++p_;
    const char* begin = p_;
    while (p_ < end_ && !IsSpace(*p_)) ++p_;
    return std::string_view(begin, static_cast<size_t>(p_ - begin));
  }

  bool AtEnd() {
    while (p_ < end_ && IsSpace(*p_)) ++p_;
    return p_ == end_;
  }

 private:
  const char* p_;
  const char* end_;
};

// Parses a whole token as a finite double; sets *is_integer when it was a
// plain integer (the log's XY pairs), which allows an exact hypot.
bool ParseDouble(std::string_view token, double* value, bool* is_integer) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin == end) return false;
  long long integer = 0;
  auto [ptr, ec] = std::from_chars(begin, end, integer);
  if (ec == std::errc() && ptr == end) {
    *value = static_cast<double>(integer);
    *is_integer = true;
    return true;
  }
  *is_integer = false;
  auto [ptr2, ec2] = std::from_chars(begin, end, *value);
  return ec2 == std::errc() && ptr2 == end && std::isfinite(*value);
}

std::string Quote(std::string_view token) {
  constexpr size_t kMax = 40;
  std::string out = "'";
  out.append(token.substr(0, kMax));
  if (token.size() > kMax) out.append("...");
  out.append("'");
  return out;
}

// Parses exactly `count` finite numbers from `value` into out[0..count).
void ParseNumbers(std::string_view value, int count, double* out, int64_t line,
                  const std::string& field, const char* names[]) {
  NumberScanner scanner(value);
  for (int i = 0; i < count; ++i) {
    const std::string_view token = scanner.Token();
    if (token.empty()) {
      throw FieldError{line, field,
                       "expected " + std::to_string(count) + " numbers, got " + std::to_string(i)};
    }
    bool is_integer = false;
    if (!ParseDouble(token, &out[i], &is_integer)) {
      throw FieldError{line, field,
                       std::string(names[i]) + " is not a finite number: " + Quote(token)};
    }
  }
  if (!scanner.AtEnd()) {
    throw FieldError{line, field, "expected " + std::to_string(count) + " numbers, got more"};
  }
}

void ParseScan(std::string_view value, int64_t line, Scan* scan) {
  NumberScanner scanner(value);
  int numbers = 0;
  double xy[2];
  bool integer[2];
  for (; numbers < kScanNumbers; ++numbers) {
    const std::string_view token = scanner.Token();
    if (token.empty()) break;
    const int k = numbers & 1;
    if (!ParseDouble(token, &xy[k], &integer[k])) {
      throw FieldError{line, kScanI,
                       std::string("pair ") + std::to_string(numbers / 2) + (k ? " y" : " x") +
                           " is not a finite number: " + Quote(token)};
    }
    if (k == 1) {
      double r;
      constexpr double kExact = 67108864.0;  // 2^26: x*x + y*y is exact in a double
      if (integer[0] && integer[1] && std::fabs(xy[0]) < kExact && std::fabs(xy[1]) < kExact) {
        r = std::sqrt(xy[0] * xy[0] + xy[1] * xy[1]);  // exact sum, correctly rounded root
      } else {
        r = std::hypot(xy[0], xy[1]);
      }
      scan->ranges_mm[static_cast<size_t>(numbers / 2)] = r;
    }
  }
  while (!scanner.Token().empty()) ++numbers;
  if (numbers != kScanNumbers) {
    throw FieldError{line, kScanI,
                     "expected " + std::to_string(kScanBeams) + " XY pairs (" +
                         std::to_string(kScanNumbers) + " numbers), got " + std::to_string(numbers) +
                         " numbers"};
  }
}

}  // namespace

std::string VelocityProblem(double trans_mm_s, double rot_deg_s) {
  const auto describe = [](const char* name, double value, const char* unit, double bound) {
    char buffer[160];
    std::snprintf(buffer, sizeof(buffer), "%s %.6g %s is beyond any robot (|%s| <= %.0f %s)", name, value, unit,
                  name, bound, unit);
    return std::string(buffer);
  };
  if (!(std::abs(trans_mm_s) <= kMaxRecordTranslationMmS)) {
    return describe("translation", trans_mm_s, "mm/s", kMaxRecordTranslationMmS);
  }
  if (!(std::abs(rot_deg_s) <= kMaxRecordRotationDegS)) {
    return describe("rotation", rot_deg_s, "deg/s", kMaxRecordRotationDegS);
  }
  return "";
}

ScanLogReader::ScanLogReader(const std::string& path, ScanLogReaderOptions options)
    : path_(path), options_(options), line_buffer_(kMaxLineBytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScanLogError(path_, 0, "file", "is a directory, not a scan log");
  }
  in_.open(path, std::ios::binary);
  if (!in_) {
    throw ScanLogError(path_, 0, "file", std::string("cannot open for reading: ") + std::strerror(errno));
  }
  const uintmax_t size = std::filesystem::file_size(path, ec);
  bytes_ = ec ? 0 : static_cast<uint64_t>(size);
}

bool ScanLogReader::ReadLine() {
  if (eof_) return false;
  // istream::getline into a fixed buffer, not std::getline into a string: a
  // file without newlines (not a log) must not be read into memory whole.
  in_.getline(line_buffer_.data(), static_cast<std::streamsize>(line_buffer_.size()));
  const std::streamsize extracted = in_.gcount();
  if (in_.bad()) throw ScanLogError(path_, line_number_ + 1, "file", "read error");
  if (in_.eof()) {
    if (extracted == 0) {
      eof_ = true;
      return false;
    }
    last_line_unterminated_ = true;
    line_.assign(line_buffer_.data(), static_cast<size_t>(extracted));
  } else if (in_.fail()) {
    throw ScanLogError(path_, line_number_ + 1, "line",
                       "longer than " + std::to_string(kMaxLineBytes - 1) +
                           " bytes: not a scan log?");
  } else {
    last_line_unterminated_ = false;
    line_.assign(line_buffer_.data(), static_cast<size_t>(extracted - 1));  // without '\n'
  }
  ++line_number_;
  bytes_read_ += static_cast<uint64_t>(extracted);
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  return true;
}

void ScanLogReader::SkipBadRecord(const std::string& message) {
  ++bad_records_skipped_;
  if (bad_record_messages_.size() < kMaxKeptBadRecordMessages) {
    bad_record_messages_.push_back(message);
  }
}

bool ScanLogReader::Next(ScanLogRecord* record) {
  while (true) {
    // Find the start of the next record.
    while (!have_pending_line_) {
      if (!ReadLine()) {
        if (records_read_ == 0 && bad_records_skipped_ == 0) {
          throw ScanLogError(path_, line_number_ == 0 ? 1 : line_number_, kScanId,
                             line_number_ == 0 ? "empty file, no record"
                                               : "no record in the file (no scanIId: line)");
        }
        // Skipping bad records is for a few broken ones in a log, not for a
        // file that is no log at all.
        if (records_read_ == 0) {
          throw ScanLogError(path_, line_number_, kScanId,
                             "no good record in the file (" + std::to_string(bad_records_skipped_) +
                                 " bad records skipped, the first: " + bad_record_messages_.front() + ")");
        }
        return false;
      }
      std::string_view key, value;
      const size_t first = line_.find_first_not_of(" \t");
      if (first == std::string::npos || line_[first] == '#') continue;
      if (!SplitKey(line_, &key, &value)) {
        // Before the first record a stray line is an error like any other.
        const FieldError error{line_number_, "line", "not a 'key: value' line: " + Quote(line_)};
        if (!options_.skip_bad_records) {
          throw ScanLogError(path_, error.line, error.field, error.message);
        }
        SkipBadRecord(FormatFileLineError(path_, error.line, error.field, error.message));
        continue;
      }
      if (key == kScanId) {
        have_pending_line_ = true;
      } else if (key == kTime || key == kRunTime || key == kVelocities || key == kRobotGlobal || key == kScanI) {
        const FieldError error{line_number_, std::string(key),
                               "outside a record (no scanIId: line before it)"};
        if (!options_.skip_bad_records) {
          throw ScanLogError(path_, error.line, error.field, error.message);
        }
        SkipBadRecord(FormatFileLineError(path_, error.line, error.field, error.message));
      }
      // locationTypes: and unknown keys are skipped.
    }
    try {
      if (ParseRecord(record)) {
        ++records_read_;
        return true;
      }
    } catch (const FieldError& error) {
      std::string message = error.message;
      if (last_line_unterminated_) {
        message += " (the file does not end with a newline: truncated?)";
      }
      if (!options_.skip_bad_records) throw ScanLogError(path_, error.line, error.field, message);
      SkipBadRecord(FormatFileLineError(path_, error.line, error.field, message));
      // Resynchronise at the next scanIId: line.
      while (!have_pending_line_ && ReadLine()) {
        std::string_view key, value;
        if (SplitKey(line_, &key, &value) && key == kScanId) have_pending_line_ = true;
      }
    }
  }
}

// Parses the record whose scanIId: line is in line_. Leaves the next
// record's scanIId: line pending. Throws FieldError; *record is only written
// when the whole record is good.
bool ScanLogReader::ParseRecord(ScanLogRecord* record) {
  have_pending_line_ = false;
  const int64_t start_line = line_number_;
  ScanLogRecord parsed;
  {
    std::string_view key, value;
    SplitKey(line_, &key, &value);
    NumberScanner scanner(value);
    const std::string_view token = scanner.Token();
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), parsed.scan_id);
    if (token.empty() || ec != std::errc() || ptr != token.data() + token.size() ||
        !scanner.AtEnd()) {
      throw FieldError{start_line, kScanId, "not an integer: " + Quote(value)};
    }
  }
  bool has_time = false, has_run_time = false, has_velocities = false, has_pose = false, has_scan = false;
  auto check_duplicate = [&](bool* seen, const char* field) {
    if (*seen) {
      throw FieldError{line_number_, field,
                       "appears twice in the record starting at line " + std::to_string(start_line)};
    }
    *seen = true;
  };
  while (ReadLine()) {
    const size_t first = line_.find_first_not_of(" \t");
    if (first == std::string::npos || line_[first] == '#') continue;
    std::string_view key, value;
    if (!SplitKey(line_, &key, &value)) {
      throw FieldError{line_number_, "line", "not a 'key: value' line: " + Quote(line_)};
    }
    if (key == kScanId) {
      have_pending_line_ = true;
      break;
    }
    if (key == kTime) {
      check_duplicate(&has_time, kTime);
      static const char* names[] = {"time"};
      ParseNumbers(value, 1, &parsed.time_s, line_number_, kTime, names);
    } else if (key == kRunTime) {
      check_duplicate(&has_run_time, kRunTime);
      static const char* names[] = {"run time"};
      double run_time = 0.0;
      ParseNumbers(value, 1, &run_time, line_number_, kRunTime, names);
      if (!(run_time >= 0.0)) throw FieldError{line_number_, kRunTime, "negative: " + Quote(value)};
      parsed.run_time_s = run_time;
    } else if (key == kVelocities) {
      check_duplicate(&has_velocities, kVelocities);
      static const char* names[] = {"translation", "rotation", "vertical"};
      double v[3];
      ParseNumbers(value, 3, v, line_number_, kVelocities, names);
      const std::string problem = VelocityProblem(v[0], v[1]);
      if (!problem.empty()) throw FieldError{line_number_, kVelocities, problem};
      parsed.trans_mm_s = v[0];
      parsed.rot_deg_s = v[1];
      parsed.vertical = v[2];
    } else if (key == kRobotGlobal) {
      check_duplicate(&has_pose, kRobotGlobal);
      static const char* names[] = {"x", "y", "heading"};
      double v[3];
      ParseNumbers(value, 3, v, line_number_, kRobotGlobal, names);
      parsed.robot_global = Pose2D{v[0], v[1], v[2]};
    } else if (key == kScanI) {
      check_duplicate(&has_scan, kScanI);
      ParseScan(value, line_number_, &parsed.scan);
    }
    // locationTypes: and unknown keys inside a record are skipped too.
  }
  const std::string where = "missing in the record starting at line " + std::to_string(start_line);
  if (!has_time) throw FieldError{start_line, kTime, where};
  if (!has_velocities) throw FieldError{start_line, kVelocities, where};
  if (!has_pose) throw FieldError{start_line, kRobotGlobal, where};
  if (!has_scan) throw FieldError{start_line, kScanI, where};
  parsed.scan.time_s = parsed.time_s;
  *record = parsed;
  return true;
}

namespace {

// Beam directions, computed once.
struct BeamTrig {
  std::array<double, kScanBeams> cos{}, sin{};
  BeamTrig() {
    for (int i = 0; i < kScanBeams; ++i) {
      const double rad = BeamAngleDeg(i) * M_PI / 180.0;
      cos[static_cast<size_t>(i)] = std::cos(rad);
      sin[static_cast<size_t>(i)] = std::sin(rad);
    }
    // Exact values where the angle is a multiple of 90 degrees.
    cos[80] = 1.0;
    sin[80] = 0.0;
  }
};

const BeamTrig& Trig() {
  static const BeamTrig trig;
  return trig;
}

// Of the 9 integer points around the beam's end point (r cos, r sin), the
// one whose distance from the origin is at or just beyond r. Reading back
// then gives r' in [r, r + 1): valid readings stay valid, 3995 stays 3995
// (the reader clamps) and D of an integer reading is unchanged, which
// round-to-nearest would break (450 mm at +80 deg reads 449.8, D 4 not 5).
void IntegerEndPoint(double r, double cos, double sin, long long* x, long long* y) {
  const long long x0 = std::llround(r * cos);
  const long long y0 = std::llround(r * sin);
  double best_excess = std::numeric_limits<double>::infinity();
  for (long long dx = -1; dx <= 1; ++dx) {
    for (long long dy = -1; dy <= 1; ++dy) {
      const double cx = static_cast<double>(x0 + dx);
      const double cy = static_cast<double>(y0 + dy);
      const double excess = std::sqrt(cx * cx + cy * cy) - r;  // as the reader computes it
      if (excess >= 0.0 && excess < best_excess) {
        best_excess = excess;
        *x = x0 + dx;
        *y = y0 + dy;
      }
    }
  }
}

void AppendDouble(double value, std::string* out) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, ptr);
}

void AppendInt(long long value, std::string* out) {
  char buffer[24];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, ptr);
}

void CheckFinite(double value, const char* field) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("scan log record has a non-finite ") + field);
  }
}

}  // namespace

ScanLogWriter::ScanLogWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error(path + ": cannot open for writing");
}

ScanLogWriter::~ScanLogWriter() {
  if (file_) std::fclose(file_);
}

void ScanLogWriter::Write(const ScanLogRecord& record) {
  CheckFinite(record.time_s, "time");
  if (record.run_time_s) CheckFinite(*record.run_time_s, "run time");
  CheckFinite(record.trans_mm_s, "translation velocity");
  CheckFinite(record.rot_deg_s, "rotation velocity");
  CheckFinite(record.vertical, "vertical velocity");
  CheckFinite(record.robot_global.x_mm, "robotGlobal x");
  CheckFinite(record.robot_global.y_mm, "robotGlobal y");
  CheckFinite(record.robot_global.theta_deg, "robotGlobal heading");
  buffer_.clear();
  if (!header_written_) buffer_.append("locationTypes: robot robotGlobal\n");
  buffer_.append("scanIId: ");
  AppendInt(record.scan_id, &buffer_);
  buffer_.append("\ntime: ");
  AppendDouble(record.time_s, &buffer_);
  if (record.run_time_s) {
    buffer_.append("\nrunTime: ");
    AppendDouble(*record.run_time_s, &buffer_);
  }
  buffer_.append("\nvelocities: ");
  AppendDouble(record.trans_mm_s, &buffer_);
  buffer_.push_back(' ');
  AppendDouble(record.rot_deg_s, &buffer_);
  buffer_.push_back(' ');
  AppendDouble(record.vertical, &buffer_);
  buffer_.append("\nrobotGlobal: ");
  AppendDouble(record.robot_global.x_mm, &buffer_);
  buffer_.push_back(' ');
  AppendDouble(record.robot_global.y_mm, &buffer_);
  buffer_.push_back(' ');
  AppendDouble(record.robot_global.theta_deg, &buffer_);
  buffer_.append("\nscanI:");
  const BeamTrig& trig = Trig();
  for (int i = 0; i < kScanBeams; ++i) {
    const std::optional<double> r = ValidReadingMm(record.scan.ranges_mm[static_cast<size_t>(i)]);
    long long x = 0, y = 0;
    if (r) IntegerEndPoint(*r, trig.cos[static_cast<size_t>(i)], trig.sin[static_cast<size_t>(i)], &x, &y);
    buffer_.push_back(' ');
    AppendInt(x, &buffer_);
    buffer_.push_back(' ');
    AppendInt(y, &buffer_);
  }
  buffer_.push_back('\n');
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size() ||
      std::fflush(file_) != 0) {
    throw std::runtime_error(path_ + ": write failed");
  }
  header_written_ = true;
}

}  // namespace bayes_imitation
