// The SCIP 2.0 codec on any bytes (lines split at LF, as the driver reads
// them): reply parsing, PP parameters, scan decoding, command parsing; and
// the round trips the driver and the emulator rely on: a parsed command
// formats back to itself, an encoded scan decodes to the same values.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "bayes_imitation/urg/scip_codec.h"
#include "fuzz_util.h"

using namespace bayes_imitation;
using namespace bayes_imitation::urg;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }

  // The first line as a command, as the emulator reads it.
  ScanRequest request;
  const std::string status = ParseScanCommand(lines.front(), 1080, &request);
  DescribeStatus(std::string_view(lines.front()).substr(0, 2), status);
  if (status == "00") {
    ScanRequest again;
    if (ParseScanCommand(FormatScanCommand(request), 1080, &again) != "00" || again.start_step != request.start_step ||
        again.end_step != request.end_step || again.cluster != request.cluster || again.skip != request.skip ||
        again.scan_count != request.scan_count || again.chars_per_value != request.chars_per_value ||
        again.continuous != request.continuous) {
      fuzz::Broken("a parsed scan command does not format back to itself: " + lines.front());
    }
  }

  // The whole input as a reply block, as the driver reads it.
  ScipReply reply;
  std::string message;
  if (ParseReply(lines, &reply, &message) == ScipError::kNone) {
    const KeyValueLines values = ParseKeyValueLines(reply.lines);
    UrgParameters params;
    if (ParseParameters(values, &params, &message)) {
      const int step = AngleRadToStep(params, StepToAngleRad(params, params.afrt));
      if (step < params.amin || step > params.amax) fuzz::Broken("AngleRadToStep left AMIN..AMAX");
    }
    ScanValues scan;
    if (status == "00") {
      const int expected = ScanValueCount(request.start_step, request.end_step, request.cluster);
      DecodeScanLines(reply.lines, request.chars_per_value, expected, &scan, &message);
    }
    for (const int chars : {2, 3}) DecodeScanLines(reply.lines, chars, 1, &scan, &message);
  }

  // Values from the input bytes, encoded and decoded again.
  for (const int chars : {2, 3}) {
    const uint32_t limit = chars == 2 ? (1u << 12) : (1u << 18);
    std::vector<uint32_t> values;
    for (size_t i = 0; i + 1 < size && values.size() < 1200; i += 2) {
      values.push_back((static_cast<uint32_t>(data[i]) << 8 | data[i + 1]) * 4u % limit);
    }
    const std::vector<std::string> encoded = EncodeScanLines(static_cast<uint32_t>(size), values, chars);
    ScanValues decoded;
    if (DecodeScanLines(encoded, chars, static_cast<int>(values.size()), &decoded, &message) != ScipError::kNone ||
        decoded.values_mm != values || decoded.timestamp_ms != static_cast<uint32_t>(size)) {
      fuzz::Broken("an encoded scan does not decode to its values: " + message);
    }
  }
  return 0;
}
