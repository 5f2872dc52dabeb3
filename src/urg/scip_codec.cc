#include "bayes_imitation/urg/scip_codec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace bayes_imitation {
namespace urg {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool IsDigits(std::string_view text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

int ToInt(std::string_view digits) {
  int value = 0;
  for (char c : digits) value = value * 10 + (c - '0');
  return value;
}

bool ParseIntValue(const KeyValueLines& lines, const std::string& key, int* value,
                   std::string* message) {
  const auto it = lines.values.find(key);
  if (it == lines.values.end()) {
    *message = "PP reply has no " + key + " line";
    return false;
  }
  if (!IsDigits(it->second) || it->second.size() > 9) {
    *message = "PP " + key + " is not a number: '" + it->second + "'";
    return false;
  }
  *value = ToInt(it->second);
  return true;
}

}  // namespace

char ScipChecksum(std::string_view payload) {
  unsigned sum = 0;
  for (unsigned char c : payload) sum += c;
  return static_cast<char>((sum & 0x3F) + 0x30);
}

std::string WithChecksum(std::string_view payload) {
  std::string line(payload);
  line.push_back(ScipChecksum(payload));
  return line;
}

bool VerifyLine(std::string_view line, std::string_view* payload) {
  if (line.empty()) return false;
  const std::string_view body = line.substr(0, line.size() - 1);
  if (ScipChecksum(body) != line.back()) return false;
  if (payload != nullptr) *payload = body;
  return true;
}

std::optional<std::string> EncodeValue(uint32_t value, int chars) {
  if (chars < 1 || chars > 4) return std::nullopt;
  if (chars < 4 && value >= (1u << (6 * chars))) return std::nullopt;
  std::string text(static_cast<size_t>(chars), '0');
  for (int i = chars - 1; i >= 0; --i) {
    text[static_cast<size_t>(i)] = static_cast<char>((value & 0x3F) + 0x30);
    value >>= 6;
  }
  return text;
}

std::optional<uint32_t> DecodeValue(std::string_view chars) {
  if (chars.empty() || chars.size() > 4) return std::nullopt;
  uint32_t value = 0;
  for (unsigned char c : chars) {
    if (c < 0x30 || c > 0x6F) return std::nullopt;
    value = (value << 6) | (c - 0x30u);
  }
  return value;
}

ScipError ParseReply(const std::vector<std::string>& block, ScipReply* reply,
                     std::string* message) {
  if (block.size() < 2) {
    *message = "reply has " + std::to_string(block.size()) + " line(s), expected echo and status";
    return ScipError::kMalformed;
  }
  reply->echo = block[0];
  const std::string& status = block[1];
  if (status.size() == 1) {
    reply->status = status;  // SCIP 1.1 style status without checksum
  } else if (status.size() == 3) {
    std::string_view payload;
    if (!VerifyLine(status, &payload)) {
      *message = "status line '" + status + "' of '" + reply->echo + "' has a bad checksum";
      return ScipError::kChecksum;
    }
    reply->status = std::string(payload);
  } else {
    *message = "status line '" + status + "' of '" + reply->echo + "' has a bad length";
    return ScipError::kMalformed;
  }
  reply->lines.assign(block.begin() + 2, block.end());
  return ScipError::kNone;
}

KeyValueLines ParseKeyValueLines(const std::vector<std::string>& lines) {
  KeyValueLines result;
  for (const std::string& line : lines) {
    const size_t semicolon = line.rfind(';');
    const size_t colon = line.find(':');
    if (semicolon == std::string::npos || colon == std::string::npos || colon == 0 ||
        colon > semicolon || semicolon + 2 != line.size()) {
      ++result.unparsed_lines;
      continue;
    }
    const std::string_view payload = std::string_view(line).substr(0, semicolon);
    if (ScipChecksum(payload) != line.back()) ++result.bad_checksum_lines;
    result.values[line.substr(0, colon)] = line.substr(colon + 1, semicolon - colon - 1);
  }
  return result;
}

bool ParseParameters(const KeyValueLines& lines, UrgParameters* params, std::string* message) {
  UrgParameters p;
  const auto model = lines.values.find("MODL");
  if (model != lines.values.end()) p.model = model->second;
  if (!ParseIntValue(lines, "DMIN", &p.dmin_mm, message) ||
      !ParseIntValue(lines, "DMAX", &p.dmax_mm, message) ||
      !ParseIntValue(lines, "ARES", &p.ares, message) ||
      !ParseIntValue(lines, "AMIN", &p.amin, message) ||
      !ParseIntValue(lines, "AMAX", &p.amax, message) ||
      !ParseIntValue(lines, "AFRT", &p.afrt, message) ||
      !ParseIntValue(lines, "SCAN", &p.scan_rpm, message)) {
    return false;
  }
  if (p.ares <= 0 || p.amin > p.amax || p.afrt < p.amin || p.afrt > p.amax ||
      p.dmin_mm >= p.dmax_mm || p.scan_rpm <= 0) {
    *message = "PP values are inconsistent (ARES " + std::to_string(p.ares) + ", AMIN " +
               std::to_string(p.amin) + ", AMAX " + std::to_string(p.amax) + ", AFRT " +
               std::to_string(p.afrt) + ", DMIN " + std::to_string(p.dmin_mm) + ", DMAX " +
               std::to_string(p.dmax_mm) + ", SCAN " + std::to_string(p.scan_rpm) + ")";
    return false;
  }
  *params = p;
  return true;
}

double StepToAngleRad(const UrgParameters& params, double step) {
  return (step - params.afrt) * 2.0 * kPi / params.ares;
}

int AngleRadToStep(const UrgParameters& params, double angle_rad) {
  if (!std::isfinite(angle_rad)) return angle_rad > 0 ? params.amax : params.amin;
  const double step = params.afrt + angle_rad * params.ares / (2.0 * kPi);
  if (step <= params.amin) return params.amin;
  if (step >= params.amax) return params.amax;
  return static_cast<int>(std::lround(step));
}

int ScanValueCount(int start_step, int end_step, int cluster) {
  if (end_step < start_step) return 0;
  const int c = std::max(cluster, 1);
  return (end_step - start_step + c) / c;
}

ScipError DecodeScanLines(const std::vector<std::string>& lines, int chars_per_value,
                          int expected_values, ScanValues* scan, std::string* message) {
  if (lines.empty()) {
    *message = "scan reply has no time stamp line";
    return ScipError::kMalformed;
  }
  std::string_view payload;
  if (!VerifyLine(lines[0], &payload)) {
    *message = "time stamp line '" + lines[0] + "' has a bad checksum";
    return ScipError::kChecksum;
  }
  const auto timestamp = payload.size() == 4 ? DecodeValue(payload) : std::nullopt;
  if (!timestamp) {
    *message = "time stamp line '" + lines[0] + "' is not 4 encoded characters";
    return ScipError::kMalformed;
  }
  std::string joined;
  joined.reserve(static_cast<size_t>(expected_values * chars_per_value));
  for (size_t i = 1; i < lines.size(); ++i) {
    if (!VerifyLine(lines[i], &payload)) {
      *message = "data line " + std::to_string(i) + " has a bad checksum";
      return ScipError::kChecksum;
    }
    if (payload.empty() || payload.size() > static_cast<size_t>(kMaxDataBlockChars) ||
        (i + 1 < lines.size() && payload.size() != static_cast<size_t>(kMaxDataBlockChars))) {
      *message = "data line " + std::to_string(i) + " has " + std::to_string(payload.size()) +
                 " characters";
      return ScipError::kMalformed;
    }
    joined.append(payload);
  }
  if (joined.size() != static_cast<size_t>(expected_values * chars_per_value)) {
    *message = "scan has " + std::to_string(joined.size()) + " data characters, expected " +
               std::to_string(expected_values * chars_per_value);
    return ScipError::kMalformed;
  }
  ScanValues result;
  result.timestamp_ms = *timestamp;
  result.values_mm.resize(static_cast<size_t>(expected_values));
  for (int j = 0; j < expected_values; ++j) {
    const auto value = DecodeValue(
        std::string_view(joined).substr(static_cast<size_t>(j * chars_per_value),
                                        static_cast<size_t>(chars_per_value)));
    if (!value) {
      *message = "value " + std::to_string(j) + " has a character outside 0x30..0x6F";
      return ScipError::kMalformed;
    }
    result.values_mm[static_cast<size_t>(j)] = *value;
  }
  *scan = std::move(result);
  return ScipError::kNone;
}

std::vector<std::string> EncodeScanLines(uint32_t timestamp_ms,
                                         const std::vector<uint32_t>& values_mm,
                                         int chars_per_value) {
  std::vector<std::string> lines;
  lines.push_back(WithChecksum(*EncodeValue(timestamp_ms & 0xFFFFFFu, 4)));
  const uint32_t max_value = (1u << (6 * chars_per_value)) - 1;
  std::string joined;
  for (uint32_t v : values_mm) joined += *EncodeValue(std::min(v, max_value), chars_per_value);
  for (size_t i = 0; i < joined.size(); i += kMaxDataBlockChars) {
    lines.push_back(WithChecksum(std::string_view(joined).substr(i, kMaxDataBlockChars)));
  }
  return lines;
}

std::string FormatScanCommand(const ScanRequest& request) {
  char text[32];
  const char type = request.continuous ? 'M' : 'G';
  const char encoding = request.chars_per_value == 2 ? 'S' : 'D';
  if (request.continuous) {
    std::snprintf(text, sizeof(text), "%c%c%04d%04d%02d%01d%02d", type, encoding,
                  request.start_step, request.end_step, request.cluster, request.skip,
                  request.scan_count);
  } else {
    std::snprintf(text, sizeof(text), "%c%c%04d%04d%02d", type, encoding, request.start_step,
                  request.end_step, request.cluster);
  }
  return text;
}

std::string ParseScanCommand(std::string_view command, int max_step, ScanRequest* request) {
  if (command.size() < 2) return "0C";
  ScanRequest r;
  const char type = command[0];
  const char encoding = command[1];
  if ((type != 'M' && type != 'G') || (encoding != 'D' && encoding != 'S')) return "0E";
  r.continuous = type == 'M';
  r.chars_per_value = encoding == 'S' ? 2 : 3;
  const size_t length = r.continuous ? 15 : 12;
  // Parameters may be followed by ";string", which the reply echoes.
  std::string_view params = command.substr(2, command.find(';') == std::string_view::npos
                                                  ? std::string_view::npos
                                                  : command.find(';') - 2);
  if (params.size() + 2 < length) return "0C";
  if (params.size() + 2 > length) return "0C";
  if (!IsDigits(params.substr(0, 4))) return "01";
  if (!IsDigits(params.substr(4, 4))) return "02";
  if (!IsDigits(params.substr(8, 2))) return "03";
  r.start_step = ToInt(params.substr(0, 4));
  r.end_step = ToInt(params.substr(4, 4));
  r.cluster = ToInt(params.substr(8, 2));
  if (r.continuous) {
    if (!IsDigits(params.substr(10, 1))) return "06";
    if (!IsDigits(params.substr(11, 2))) return "07";
    r.skip = ToInt(params.substr(10, 1));
    r.scan_count = ToInt(params.substr(11, 2));
  }
  if (r.end_step > max_step || r.start_step > max_step) return "04";
  if (r.end_step < r.start_step) return "05";
  if (r.cluster == 0) r.cluster = 1;
  *request = r;
  return "00";
}

std::string DescribeStatus(std::string_view command, std::string_view status) {
  const std::string cmd(command.substr(0, std::min<size_t>(2, command.size())));
  const std::string s(status);
  if (s == "00") return "OK";
  if (s == "99") return "data follows";
  if (s == "0A" || s == "0B") return "command not accepted (" + s + ")";
  if (s == "0C") return "missing or extra parameters (0C)";
  if (s == "0D" || s == "0E") return "undefined command (" + s + ")";
  if (s.size() == 2 && s[0] == '0' && s[1] >= 'F' && s[1] <= 'I') return "invalid command (" + s + ")";
  if (cmd == "BM") {
    if (s == "01") return "laser malfunction (01)";
    if (s == "02") return "laser already on (02)";
  }
  if (cmd == "MD" || cmd == "MS" || cmd == "GD" || cmd == "GS") {
    if (s == "01") return "start step not numeric (01)";
    if (s == "02") return "end step not numeric (02)";
    if (s == "03") return "cluster count not numeric (03)";
    if (s == "04") return "end step out of range (04)";
    if (s == "05") return "end step smaller than start step (05)";
    if (s == "06") return "scan interval not numeric (06)";
    if (s == "07") return "number of scans not numeric (07)";
    if (s == "10") return "laser is off (10)";
  }
  if (s == "98") return "resumed after a hardware trouble (98)";
  if (s.size() == 2 && IsDigits(s)) {
    const int code = ToInt(s);
    if (code >= 21 && code <= 49) return "processing stopped (" + s + ")";
    if (code >= 50 && code <= 97) return "hardware trouble (" + s + ")";
  }
  if (s == "E") return "SCIP 1.1 error reply (E)";
  return "status " + s;
}

}  // namespace urg
}  // namespace bayes_imitation
