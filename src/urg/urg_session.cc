#include "bayes_imitation/urg/urg_session.h"

#include <cstdio>

namespace bayes_imitation {
namespace urg {
namespace {

UrgResult Fail(UrgResult::Code code, std::string message) {
  UrgResult r;
  r.code = code;
  r.message = std::move(message);
  return r;
}

UrgResult FromScipError(ScipError error, const std::string& message) {
  return Fail(error == ScipError::kChecksum ? UrgResult::Code::kChecksum
                                            : UrgResult::Code::kMalformed,
              message);
}

std::string Value(const KeyValueLines& lines, const std::string& key) {
  const auto it = lines.values.find(key);
  return it == lines.values.end() ? std::string() : it->second;
}

}  // namespace

const char* ToString(UrgResult::Code code) {
  switch (code) {
    case UrgResult::Code::kOk: return "ok";
    case UrgResult::Code::kTimeout: return "timeout";
    case UrgResult::Code::kIoError: return "i/o error";
    case UrgResult::Code::kChecksum: return "checksum error";
    case UrgResult::Code::kMalformed: return "malformed reply";
    case UrgResult::Code::kDeviceError: return "device error";
  }
  return "?";
}

UrgSession::UrgSession(TransportInterface* transport, double timeout_s)
    : transport_(transport),
      timeout_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(timeout_s))) {}

UrgResult UrgSession::ReadBlock(std::chrono::steady_clock::time_point deadline,
                                std::vector<std::string>* block,
                                std::chrono::system_clock::time_point* first_line_time) {
  block->clear();
  std::string line, error;
  for (;;) {
    const ReadStatus status = transport_->ReadLine(deadline, &line, &error);
    if (status == ReadStatus::kTimeout) {
      return Fail(UrgResult::Code::kTimeout,
                  block->empty() ? "no reply" : "reply ended early (no empty line)");
    }
    if (status == ReadStatus::kError) return Fail(UrgResult::Code::kIoError, error);
    if (line.empty()) {
      if (block->empty()) continue;
      return UrgResult::Ok();
    }
    if (block->empty() && first_line_time != nullptr) {
      *first_line_time = std::chrono::system_clock::now();
    }
    block->push_back(line);
    if (block->size() > kMaxBlockLines) {
      return Fail(UrgResult::Code::kMalformed, "reply longer than " +
                                                   std::to_string(kMaxBlockLines) + " lines");
    }
  }
}

UrgResult UrgSession::Command(const std::string& command, ScipReply* reply,
                              std::chrono::system_clock::time_point* received) {
  std::string error;
  if (!transport_->Write(command + "\n", &error)) return Fail(UrgResult::Code::kIoError, error);
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  std::vector<std::string> block;
  for (;;) {
    UrgResult r = ReadBlock(deadline, &block, received);
    if (r.code == UrgResult::Code::kTimeout || r.code == UrgResult::Code::kIoError) {
      r.message = command + ": " + r.message;
      return r;
    }
    if (!r.ok() || block.front() != command) continue;  // not our reply
    std::string message;
    const ScipError parsed = ParseReply(block, reply, &message);
    if (parsed != ScipError::kNone) return FromScipError(parsed, command + ": " + message);
    return UrgResult::Ok();
  }
}

UrgResult UrgSession::CheckStatus(const ScipReply& reply,
                                  std::initializer_list<const char*> accepted) {
  for (const char* status : accepted) {
    if (reply.status == status) return UrgResult::Ok();
  }
  return Fail(UrgResult::Code::kDeviceError,
              reply.echo + ": " + DescribeStatus(reply.echo, reply.status));
}

UrgResult UrgSession::EnterScip2(bool* switched) {
  *switched = false;
  transport_->DiscardInput();
  ScipReply reply;
  UrgResult r = Command("QT", &reply);
  if (!r.ok()) return r;
  if (reply.status == "00") return UrgResult::Ok();
  if (reply.status == "0E") {
    // Left in time-adjust mode (TM0) by an earlier user: leave it, as urg_c does.
    r = Command("TM2", &reply);
    if (!r.ok()) return r;
    r = Command("QT", &reply);
    if (!r.ok()) return r;
    return CheckStatus(reply, {"00"});
  }
  if (reply.status != "E") return CheckStatus(reply, {"00"});
  // SCIP 1.1 answers "E" to every SCIP 2.0 command.
  r = Command("SCIP2.0", &reply);
  if (!r.ok()) return r;
  if (reply.status != "0") return CheckStatus(reply, {"0"});
  r = Command("QT", &reply);
  if (!r.ok()) return r;
  r = CheckStatus(reply, {"00"});
  if (r.ok()) *switched = true;
  return r;
}

UrgResult UrgSession::KeyValueCommand(const std::string& command, KeyValueLines* lines) {
  ScipReply reply;
  UrgResult r = Command(command, &reply);
  if (!r.ok()) return r;
  r = CheckStatus(reply, {"00"});
  if (!r.ok()) return r;
  *lines = ParseKeyValueLines(reply.lines);
  return UrgResult::Ok();
}

UrgResult UrgSession::ReadVersion(VersionInfo* version) {
  KeyValueLines lines;
  const UrgResult r = KeyValueCommand("VV", &lines);
  if (!r.ok()) return r;
  version->vendor = Value(lines, "VEND");
  version->product = Value(lines, "PROD");
  version->firmware = Value(lines, "FIRM");
  version->protocol = Value(lines, "PROT");
  version->serial = Value(lines, "SERI");
  version->bad_checksum_lines = lines.bad_checksum_lines;
  version->unparsed_lines = lines.unparsed_lines;
  return UrgResult::Ok();
}

UrgResult UrgSession::ReadParameters(UrgParameters* params) {
  KeyValueLines lines;
  UrgResult r = KeyValueCommand("PP", &lines);
  if (!r.ok()) return r;
  if (lines.bad_checksum_lines > 0) {
    return Fail(UrgResult::Code::kChecksum,
                "PP: " + std::to_string(lines.bad_checksum_lines) + " line(s) with a bad checksum");
  }
  std::string message;
  if (!ParseParameters(lines, params, &message)) return Fail(UrgResult::Code::kMalformed, message);
  return UrgResult::Ok();
}

UrgResult UrgSession::ReadState(SensorState* state) {
  KeyValueLines lines;
  const UrgResult r = KeyValueCommand("II", &lines);
  if (!r.ok()) return r;
  state->laser = Value(lines, "LASR");
  state->mode = Value(lines, "MESM");
  state->status = Value(lines, "STAT");
  return UrgResult::Ok();
}

UrgResult UrgSession::LaserOn() {
  ScipReply reply;
  const UrgResult r = Command("BM", &reply);
  return r.ok() ? CheckStatus(reply, {"00", "02"}) : r;
}

UrgResult UrgSession::LaserOff() {
  ScipReply reply;
  const UrgResult r = Command("QT", &reply);
  return r.ok() ? CheckStatus(reply, {"00"}) : r;
}

UrgResult UrgSession::Reset() {
  ScipReply reply;
  const UrgResult r = Command("RS", &reply);
  return r.ok() ? CheckStatus(reply, {"00"}) : r;
}

UrgResult UrgSession::SetBitRate(int baud) {
  char command[16];
  std::snprintf(command, sizeof(command), "SS%06d", baud);
  ScipReply reply;
  const UrgResult r = Command(command, &reply);
  // 03: already at that bit rate.
  return r.ok() ? CheckStatus(reply, {"00", "03"}) : r;
}

UrgResult UrgSession::StartScanning(const ScanRequest& request) {
  ScanRequest r = request;
  r.continuous = true;
  const std::string command = FormatScanCommand(r);
  ScipReply reply;
  UrgResult result = Command(command, &reply);
  if (!result.ok()) return result;
  result = CheckStatus(reply, {"00"});
  if (!result.ok()) return result;
  stream_request_ = r;
  stream_prefix_ = command.substr(0, 13);
  return UrgResult::Ok();
}

UrgResult UrgSession::ReadScan(RawScan* scan) {
  if (stream_prefix_.empty()) return Fail(UrgResult::Code::kMalformed, "not scanning");
  std::vector<std::string> block;
  UrgResult r = ReadBlock(std::chrono::steady_clock::now() + timeout_, &block, &scan->received);
  if (!r.ok()) return r;
  if (block.front().compare(0, stream_prefix_.size(), stream_prefix_) != 0) {
    return Fail(UrgResult::Code::kMalformed, "unexpected line '" + block.front().substr(0, 32) +
                                                 "' instead of a scan");
  }
  ScipReply reply;
  std::string message;
  const ScipError parsed = ParseReply(block, &reply, &message);
  if (parsed != ScipError::kNone) return FromScipError(parsed, message);
  r = CheckStatus(reply, {"99"});
  if (!r.ok()) return r;
  const int expected = ScanValueCount(stream_request_.start_step, stream_request_.end_step,
                                      stream_request_.cluster);
  const ScipError decoded = DecodeScanLines(reply.lines, stream_request_.chars_per_value,
                                            expected, &scan->values, &message);
  if (decoded != ScipError::kNone) return FromScipError(decoded, message);
  return UrgResult::Ok();
}

UrgResult UrgSession::SingleScan(const ScanRequest& request, RawScan* scan) {
  ScanRequest r = request;
  r.continuous = false;
  ScipReply reply;
  UrgResult result = Command(FormatScanCommand(r), &reply, &scan->received);
  if (!result.ok()) return result;
  result = CheckStatus(reply, {"00"});
  if (!result.ok()) return result;
  std::string message;
  const ScipError decoded =
      DecodeScanLines(reply.lines, r.chars_per_value,
                      ScanValueCount(r.start_step, r.end_step, r.cluster), &scan->values, &message);
  if (decoded != ScipError::kNone) return FromScipError(decoded, message);
  return UrgResult::Ok();
}

}  // namespace urg
}  // namespace bayes_imitation
