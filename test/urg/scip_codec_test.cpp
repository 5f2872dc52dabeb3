// Codec tests: expected values come from the SCIP 2.0 specification's
// examples and from real URG-04LX reply lines (the SCIP 2.0 specification; docs/urg.md).

#include "bayes_imitation/urg/scip_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace bayes_imitation {
namespace urg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Real URG-04LX VV, PP and II lines, each ending with its checksum character.
const std::vector<std::string> kRealVv = {
    "VEND:Hokuyo Automatic Co.,Ltd.;[", "PROD:SOKUIKI Sensor URG-04LX;[",
    "FIRM:3.1.00(18/Jan./2007);`", "PROT:SCIP 2.0;N", "SERI:H0614967;V"};
const std::vector<std::string> kRealPp = {
    "MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);N", "DMIN:20;4", "DMAX:5600;_", "ARES:1024;\\",
    "AMIN:44;7", "AMAX:725;o", "AFRT:384;6", "SCAN:600;e"};
const std::vector<std::string> kRealIi = {"MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);N",
                                          "LASR:OFF;7", "MESM:IDLE;:",
                                          "STAT:Sensor works well.;8"};

TEST(ScipCodecTest, EncodesTheSpecificationExamples) {
  EXPECT_EQ(EncodeValue(1234, 2).value(), "CB");
  EXPECT_EQ(EncodeValue(5432, 3).value(), "1Dh");
  EXPECT_EQ(EncodeValue(16000000, 4).value(), "m2@0");
}

TEST(ScipCodecTest, DecodesTheSpecificationExamples) {
  EXPECT_EQ(DecodeValue("CB").value(), 1234u);
  EXPECT_EQ(DecodeValue("1Dh").value(), 5432u);
  EXPECT_EQ(DecodeValue("m2@0").value(), 16000000u);
  // Hand decoding: '0' = 0, 'O' = 31, '@' = 16 -> 31 * 64 + 16.
  EXPECT_EQ(DecodeValue("0O@").value(), 2000u);
}

TEST(ScipCodecTest, RejectsValuesThatDoNotFitAndBadCharacters) {
  EXPECT_FALSE(EncodeValue(4096, 2).has_value());  // 12 bits hold 0..4095
  EXPECT_EQ(EncodeValue(4095, 2).value(), "oo");
  EXPECT_FALSE(EncodeValue(1, 0).has_value());
  EXPECT_FALSE(EncodeValue(1, 5).has_value());
  EXPECT_FALSE(DecodeValue("").has_value());
  EXPECT_FALSE(DecodeValue("0p").has_value());   // 'p' = 0x70 is above 0x6F
  EXPECT_FALSE(DecodeValue("/0").has_value());   // '/' = 0x2F is below 0x30
  EXPECT_FALSE(DecodeValue("00000").has_value());
}

TEST(ScipCodecTest, StatusChecksumsMatchTheSpecification) {
  EXPECT_EQ(ScipChecksum("00"), 'P');
  EXPECT_EQ(ScipChecksum("99"), 'b');
  EXPECT_EQ(WithChecksum("00"), "00P");
}

TEST(ScipCodecTest, EveryRealUrg04lxLineChecksWithoutTheSemicolon) {
  for (const auto* lines : {&kRealVv, &kRealPp, &kRealIi}) {
    for (const std::string& line : *lines) {
      const size_t semicolon = line.rfind(';');
      ASSERT_NE(semicolon, std::string::npos) << line;
      EXPECT_EQ(ScipChecksum(line.substr(0, semicolon)), line.back()) << line;
      // Including the ';' gives a different character for these lines.
      EXPECT_NE(ScipChecksum(line.substr(0, semicolon + 1)), line.back()) << line;
    }
    const KeyValueLines parsed = ParseKeyValueLines(*lines);
    EXPECT_EQ(parsed.bad_checksum_lines, 0);
    EXPECT_EQ(parsed.unparsed_lines, 0);
  }
}

TEST(ScipCodecTest, VerifyLineSplitsThePayload) {
  std::string_view payload;
  EXPECT_TRUE(VerifyLine("00P", &payload));
  EXPECT_EQ(payload, "00");
  EXPECT_FALSE(VerifyLine("00Q", &payload));
  EXPECT_FALSE(VerifyLine("", &payload));
}

TEST(ScipCodecTest, ParsesTheRealParameters) {
  UrgParameters p;
  std::string message;
  ASSERT_TRUE(ParseParameters(ParseKeyValueLines(kRealPp), &p, &message)) << message;
  EXPECT_EQ(p.model, "URG-04LX(Hokuyo Automatic Co.,Ltd.)");
  EXPECT_EQ(p.dmin_mm, 20);
  EXPECT_EQ(p.dmax_mm, 5600);
  EXPECT_EQ(p.ares, 1024);
  EXPECT_EQ(p.amin, 44);
  EXPECT_EQ(p.amax, 725);
  EXPECT_EQ(p.afrt, 384);
  EXPECT_EQ(p.scan_rpm, 600);
}

TEST(ScipCodecTest, MissingOrBadParameterIsNamed) {
  std::vector<std::string> lines = kRealPp;
  lines.erase(lines.begin() + 4);  // AMIN
  UrgParameters p;
  std::string message;
  EXPECT_FALSE(ParseParameters(ParseKeyValueLines(lines), &p, &message));
  EXPECT_NE(message.find("AMIN"), std::string::npos) << message;
  lines = kRealPp;
  lines[3] = WithChecksum("ARES:10x4").insert(9, ";");
  EXPECT_FALSE(ParseParameters(ParseKeyValueLines(lines), &p, &message));
  EXPECT_NE(message.find("ARES"), std::string::npos) << message;
}

TEST(ScipCodecTest, ToleratesTheVvQuirksButCountsThem) {
  std::vector<std::string> lines = kRealVv;
  lines[4] = "SERI:H0614967;X";  // wrong checksum, as some units send
  lines.push_back("H0614967");    // extra line
  const KeyValueLines parsed = ParseKeyValueLines(lines);
  EXPECT_EQ(parsed.bad_checksum_lines, 1);
  EXPECT_EQ(parsed.unparsed_lines, 1);
  EXPECT_EQ(parsed.values.at("SERI"), "H0614967");
  EXPECT_EQ(parsed.values.at("VEND"), "Hokuyo Automatic Co.,Ltd.");
  EXPECT_EQ(parsed.values.at("FIRM"), "3.1.00(18/Jan./2007)");
}

TEST(ScipCodecTest, StepGeometryOfTheUrg04lx) {
  UrgParameters p;
  std::string message;
  ASSERT_TRUE(ParseParameters(ParseKeyValueLines(kRealPp), &p, &message));
  EXPECT_DOUBLE_EQ(StepToAngleRad(p, 384), 0.0);
  EXPECT_NEAR(StepToAngleRad(p, 640), kPi / 2, 1e-12);  // 256 steps = a quarter turn
  // AMIN 44: (44 - 384) * 360 / 1024 = -119.53125 deg.
  EXPECT_NEAR(StepToAngleRad(p, 44) * 180 / kPi, -119.53125, 1e-9);
  // +-80 deg are steps 384 +- 227.56: 156.44 and 611.56 round to 156 and 612.
  EXPECT_EQ(AngleRadToStep(p, -80 * kPi / 180), 156);
  EXPECT_EQ(AngleRadToStep(p, 80 * kPi / 180), 612);
  EXPECT_EQ(AngleRadToStep(p, -kPi), 44);
  EXPECT_EQ(AngleRadToStep(p, kPi), 725);
}

TEST(ScipCodecTest, ValueCounts) {
  EXPECT_EQ(ScanValueCount(44, 725, 1), 682);
  EXPECT_EQ(ScanValueCount(44, 725, 3), 228);  // 682 / 3 = 227 full clusters + 1 partial
  EXPECT_EQ(ScanValueCount(10, 10, 1), 1);
  EXPECT_EQ(ScanValueCount(11, 10, 1), 0);
}

TEST(ScipCodecTest, DecodesScanLinesWithAValueAcrossTwoBlocks) {
  // 21 values of 1234 ("0CB") then 5432 ("1Dh"): 66 characters, so the last
  // value straddles the 64-character block boundary.
  std::string joined;
  for (int i = 0; i < 21; ++i) joined += "0CB";
  joined += "1Dh";
  const std::vector<std::string> lines = {WithChecksum("m2@0"), WithChecksum(joined.substr(0, 64)),
                                          WithChecksum(joined.substr(64))};
  ScanValues scan;
  std::string message;
  ASSERT_EQ(DecodeScanLines(lines, 3, 22, &scan, &message), ScipError::kNone) << message;
  EXPECT_EQ(scan.timestamp_ms, 16000000u);
  ASSERT_EQ(scan.values_mm.size(), 22u);
  for (int i = 0; i < 21; ++i) EXPECT_EQ(scan.values_mm[i], 1234u);
  EXPECT_EQ(scan.values_mm[21], 5432u);
  // The encoder produces the same lines.
  EXPECT_EQ(EncodeScanLines(16000000, scan.values_mm, 3), lines);
}

TEST(ScipCodecTest, TwoCharacterScans) {
  const std::vector<std::string> lines = {WithChecksum("0000"), WithChecksum("CBCB")};
  ScanValues scan;
  std::string message;
  ASSERT_EQ(DecodeScanLines(lines, 2, 2, &scan, &message), ScipError::kNone) << message;
  EXPECT_EQ(scan.values_mm, (std::vector<uint32_t>{1234, 1234}));
}

TEST(ScipCodecTest, BadScanLinesAreRejected) {
  ScanValues scan;
  std::string message;
  std::vector<std::string> lines = {WithChecksum("0000"), WithChecksum("0CB1Dh")};
  lines[1].back() = lines[1].back() == '0' ? '1' : '0';
  EXPECT_EQ(DecodeScanLines(lines, 3, 2, &scan, &message), ScipError::kChecksum);
  lines = {WithChecksum("0000"), WithChecksum("0CB1Dh")};
  EXPECT_EQ(DecodeScanLines(lines, 3, 3, &scan, &message), ScipError::kMalformed);  // too few
  lines = {WithChecksum("0000"), WithChecksum("0CB1Dp")};  // 'p' is no code
  EXPECT_EQ(DecodeScanLines(lines, 3, 2, &scan, &message), ScipError::kMalformed);
  lines = {WithChecksum("000"), WithChecksum("0CB1Dh")};  // 3-char time stamp
  EXPECT_EQ(DecodeScanLines(lines, 3, 2, &scan, &message), ScipError::kMalformed);
  // A short block in the middle (a truncated line) is malformed even when
  // its checksum happens to match.
  lines = {WithChecksum("0000"), WithChecksum("0CB"), WithChecksum("1Dh")};
  EXPECT_EQ(DecodeScanLines(lines, 3, 2, &scan, &message), ScipError::kMalformed);
  EXPECT_EQ(DecodeScanLines({}, 3, 0, &scan, &message), ScipError::kMalformed);
}

TEST(ScipCodecTest, ParsesReplies) {
  ScipReply reply;
  std::string message;
  ASSERT_EQ(ParseReply({"BM", "02R"}, &reply, &message), ScipError::kNone);
  EXPECT_EQ(reply.echo, "BM");
  EXPECT_EQ(reply.status, "02");  // '0' + '2' = 98, & 63 = 34, + 48 = 'R'
  ASSERT_EQ(ParseReply({"QT", "E"}, &reply, &message), ScipError::kNone);
  EXPECT_EQ(reply.status, "E");
  EXPECT_EQ(ParseReply({"QT", "00Q"}, &reply, &message), ScipError::kChecksum);
  EXPECT_EQ(ParseReply({"QT"}, &reply, &message), ScipError::kMalformed);
  EXPECT_EQ(ParseReply({"QT", "00PP"}, &reply, &message), ScipError::kMalformed);
  ASSERT_EQ(ParseReply({"PP", "00P", "DMIN:20;4"}, &reply, &message), ScipError::kNone);
  EXPECT_EQ(reply.lines, std::vector<std::string>{"DMIN:20;4"});
}

TEST(ScipCodecTest, FormatsScanCommands) {
  ScanRequest request;
  request.start_step = 156;
  request.end_step = 612;
  request.cluster = 1;
  EXPECT_EQ(FormatScanCommand(request), "MD0156061201000");  // the reference's example
  request.continuous = false;
  request.start_step = 44;
  request.end_step = 725;
  EXPECT_EQ(FormatScanCommand(request), "GD0044072501");
  request.chars_per_value = 2;
  EXPECT_EQ(FormatScanCommand(request), "GS0044072501");
}

TEST(ScipCodecTest, ParsesScanCommandsWithTheSpecificationStatusCodes) {
  ScanRequest r;
  ASSERT_EQ(ParseScanCommand("MD0044072503199", 768, &r), "00");
  EXPECT_TRUE(r.continuous);
  EXPECT_EQ(r.chars_per_value, 3);
  EXPECT_EQ(r.start_step, 44);
  EXPECT_EQ(r.end_step, 725);
  EXPECT_EQ(r.cluster, 3);
  EXPECT_EQ(r.skip, 1);
  EXPECT_EQ(r.scan_count, 99);
  ASSERT_EQ(ParseScanCommand("GS0044072500", 768, &r), "00");
  EXPECT_FALSE(r.continuous);
  EXPECT_EQ(r.chars_per_value, 2);
  EXPECT_EQ(r.cluster, 1);  // 00 means 1
  EXPECT_EQ(ParseScanCommand("MD0044072501000;tag", 768, &r), "00");
  EXPECT_EQ(ParseScanCommand("MDx044072501000", 768, &r), "01");
  EXPECT_EQ(ParseScanCommand("MD00440x2501000", 768, &r), "02");
  EXPECT_EQ(ParseScanCommand("MD004407250x000", 768, &r), "03");
  EXPECT_EQ(ParseScanCommand("MD0044080001000", 768, &r), "04");
  EXPECT_EQ(ParseScanCommand("MD0500010001000", 768, &r), "05");
  EXPECT_EQ(ParseScanCommand("MD004407250100x", 768, &r), "07");
  EXPECT_EQ(ParseScanCommand("MD0044072501x00", 768, &r), "06");
  EXPECT_EQ(ParseScanCommand("MD00440725", 768, &r), "0C");
}

TEST(ScipCodecTest, DescribesStatusCodes) {
  EXPECT_EQ(DescribeStatus("MD0044072501000", "04"), "end step out of range (04)");
  EXPECT_EQ(DescribeStatus("GD0044072501", "10"), "laser is off (10)");
  EXPECT_EQ(DescribeStatus("BM", "01"), "laser malfunction (01)");
  EXPECT_EQ(DescribeStatus("XX", "0E"), "undefined command (0E)");
  EXPECT_EQ(DescribeStatus("MD0044072501000", "55"), "hardware trouble (55)");
  EXPECT_EQ(DescribeStatus("MD0044072501000", "30"), "processing stopped (30)");
}

}  // namespace
}  // namespace urg
}  // namespace bayes_imitation
