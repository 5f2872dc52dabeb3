#ifndef BAYES_IMITATION_URG_SCIP_CODEC_H_
#define BAYES_IMITATION_URG_SCIP_CODEC_H_

// SCIP 2.0 codec: pure functions (no I/O) for checksums, the 6-bit character
// encoding, replies, parameter lines and scan data of Hokuyo URG lasers
// (docs/urg.md and the SCIP 2.0 specification). Unit-testable without a serial port.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bayes_imitation {
namespace urg {

// Longest data block of a reply line, without its checksum character.
constexpr int kMaxDataBlockChars = 64;

// Checksum character of a line: sum of the bytes, & 0x3F, + 0x30.
char ScipChecksum(std::string_view payload);

// `payload` followed by its checksum character.
std::string WithChecksum(std::string_view payload);

// True when the last character of `line` is the checksum of the others; the
// payload (without the checksum) is then stored in `payload` if non-null.
bool VerifyLine(std::string_view line, std::string_view* payload = nullptr);

// Encodes `value` in `chars` characters of 6 bits each (1..4), most significant
// first. Returns nullopt if the value does not fit.
std::optional<std::string> EncodeValue(uint32_t value, int chars);

// Decodes 1..4 encoded characters; nullopt if a character is outside
// 0x30..0x6F or the length is out of range.
std::optional<uint32_t> DecodeValue(std::string_view chars);

// What went wrong while parsing a reply.
enum class ScipError {
  kNone,
  kChecksum,   // a line's checksum character did not match
  kMalformed,  // wrong echo, missing lines, bad characters, wrong length
};

// One reply block (lines up to the empty line), split into its parts.
struct ScipReply {
  std::string echo;                // the command as echoed
  std::string status;              // "00", "99", ...; one character in SCIP 1.1 ("E", "0")
  std::vector<std::string> lines;  // data lines as received, checksum characters included
};

// Splits the lines of one reply block (without the final empty line). The
// status line is "SS" + checksum, or a single SCIP 1.1 character; its checksum
// is verified. On failure returns the error and describes it in `message`.
ScipError ParseReply(const std::vector<std::string>& block, ScipReply* reply,
                     std::string* message);

// KEY:value lines of VV, PP and II.
struct KeyValueLines {
  std::map<std::string, std::string> values;
  int bad_checksum_lines = 0;  // parsed anyway (some URG-04LX units get SERI wrong)
  int unparsed_lines = 0;      // not KEY:value;c (some units add an extra line)
};

// Parses "KEY:value;c" lines; the checksum covers "KEY:value" without the ';'.
KeyValueLines ParseKeyValueLines(const std::vector<std::string>& lines);

// Sensor geometry and range limits from PP.
struct UrgParameters {
  std::string model;
  int dmin_mm = 0;
  int dmax_mm = 0;
  int ares = 0;  // steps per full turn
  int amin = 0;  // first valid step
  int amax = 0;  // last valid step
  int afrt = 0;  // step pointing forward
  int scan_rpm = 0;
};

// Reads PP's MODL, DMIN, DMAX, ARES, AMIN, AMAX, AFRT and SCAN; false with a
// message naming the missing or bad key.
bool ParseParameters(const KeyValueLines& lines, UrgParameters* params, std::string* message);

// Angle of a (possibly fractional) step in radians, counter-clockwise positive
// (the URG counts steps counter-clockwise seen from above).
double StepToAngleRad(const UrgParameters& params, double step);

// Nearest step to an angle, clamped to AMIN..AMAX.
int AngleRadToStep(const UrgParameters& params, double angle_rad);

// Number of values a scan of steps start..end with `cluster` steps per value returns.
int ScanValueCount(int start_step, int end_step, int cluster);

// A decoded scan: sensor time stamp and one value per cluster.
struct ScanValues {
  uint32_t timestamp_ms = 0;
  std::vector<uint32_t> values_mm;  // values below DMIN are error codes
};

// Decodes the data lines of an MD/GD/MS/GS reply: the time stamp line, then
// data blocks that are joined before decoding. Every line's checksum is
// checked; the value count must equal `expected_values`.
ScipError DecodeScanLines(const std::vector<std::string>& lines, int chars_per_value,
                          int expected_values, ScanValues* scan, std::string* message);

// Encodes a scan reply's data lines (time stamp line, then blocks of 64 chars),
// each with its checksum. Used by the emulator.
std::vector<std::string> EncodeScanLines(uint32_t timestamp_ms,
                                         const std::vector<uint32_t>& values_mm,
                                         int chars_per_value);

// An MD/MS/GD/GS request.
struct ScanRequest {
  bool continuous = true;  // MD/MS, else GD/GS
  int chars_per_value = 3;  // 3: MD/GD, 2: MS/GS
  int start_step = 0;
  int end_step = 0;
  int cluster = 1;      // 1..99 steps per value (0 is sent as 00 and means 1)
  int skip = 0;         // MD/MS only: scans skipped between transmissions, 0..9
  int scan_count = 0;   // MD/MS only: 0 = unlimited, 1..99
};

// The command text (without LF), e.g. "MD0044072501000".
std::string FormatScanCommand(const ScanRequest& request);

// Parses an MD/MS/GD/GS command. Returns "00" and fills `request` if valid, or
// the SCIP status code the sensor answers ("01".."07", "0C") for
// parameters that are not numeric or out of range (`max_step` is the last
// step that can be requested).
std::string ParseScanCommand(std::string_view command, int max_step, ScanRequest* request);

// Readable description of a status code for a command ("MD", "BM", ...).
std::string DescribeStatus(std::string_view command, std::string_view status);

}  // namespace urg
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_URG_SCIP_CODEC_H_
