// The ARCOS codec against packets computed by hand from the protocol's
// description (docs/arcos_protocol.md): checksum = sum of big-endian byte
// pairs of the data modulo 2^16, an odd last byte XORed in; integers
// little-endian after 0x3B (positive) or 0x1B (negative, absolute value).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bayes_imitation/arcos/arcos_codec.h"

namespace bayes_imitation {
namespace arcos {
namespace {

std::string Bytes(std::initializer_list<int> values) {
  std::string s;
  for (int v : values) s.push_back(static_cast<char>(v));
  return s;
}

TEST(ArcosChecksum, SingleByteIsXoredIn) {
  // SYNC0 data {00}: no pair, odd byte 0x00 -> 0x0000.
  EXPECT_EQ(CommandPacket(cmd::kSync0), Bytes({0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
  // SYNC1 {01}: 0x0000 ^ 0x01 = 0x0001; SYNC2 {02}: 0x0002.
  EXPECT_EQ(CommandPacket(cmd::kSync1), Bytes({0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01}));
  EXPECT_EQ(CommandPacket(cmd::kSync2), Bytes({0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02}));
}

TEST(ArcosChecksum, OddLastByteNotZero) {
  // SAY-like string command 15 "AB": data {0F 2B 02 41 42}
  // pairs 0x0F2B + 0x0241 = 0x116C; odd last byte: 0x116C ^ 0x42 = 0x112E.
  EXPECT_EQ(StringCommandPacket(15, "AB"),
            Bytes({0xFA, 0xFB, 0x07, 0x0F, 0x2B, 0x02, 0x41, 0x42, 0x11, 0x2E}));
  EXPECT_EQ(Checksum(Bytes({0x0F, 0x2B, 0x02, 0x41, 0x42})), 0x112E);
}

TEST(ArcosChecksum, SumWrapsAt16Bits) {
  // VEL 32767: data {0B 3B FF 7F}: 0x0B3B + 0xFF7F = 0x10ABA -> 0x0ABA.
  EXPECT_EQ(IntCommandPacket(cmd::kVel, 32767),
            Bytes({0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0xFF, 0x7F, 0x0A, 0xBA}));
}

TEST(ArcosCommands, EnableMotorsAsTheManualShowsIt) {
  // ENABLE 1: {04 3B 01 00}: 0x043B + 0x0100 = 0x053B (the Pioneer manual's example).
  EXPECT_EQ(IntCommandPacket(cmd::kEnable, 1),
            Bytes({0xFA, 0xFB, 0x06, 0x04, 0x3B, 0x01, 0x00, 0x05, 0x3B}));
}

TEST(ArcosCommands, NegativeIntegerCarriesItsAbsoluteValue) {
  // VEL -200: {0B 1B C8 00}: 0x0B1B + 0xC800 = 0xD31B.
  EXPECT_EQ(IntCommandPacket(cmd::kVel, -200),
            Bytes({0xFA, 0xFB, 0x06, 0x0B, 0x1B, 0xC8, 0x00, 0xD3, 0x1B}));
  // RVEL 30: {15 3B 1E 00}: 0x153B + 0x1E00 = 0x333B.
  EXPECT_EQ(IntCommandPacket(cmd::kRVel, 30),
            Bytes({0xFA, 0xFB, 0x06, 0x15, 0x3B, 0x1E, 0x00, 0x33, 0x3B}));
  // Beyond 16 bits the value is clamped to what ARIA's short can carry.
  EXPECT_EQ(IntCommandPacket(cmd::kVel, -100000), IntCommandPacket(cmd::kVel, -32767));
}

TEST(ArcosCommands, Vel2PacksLeftHighRightLow) {
  // Left 100 mm/s, right -60 mm/s, divisor 20: left 5 = 0x05, right -3 = 0xFD;
  // word 0x05FD (positive): {20 3B FD 05}: 0x203B + 0xFD05 = 0x11D40 -> 0x1D40.
  EXPECT_EQ(Vel2Packet(100, -60, 20),
            Bytes({0xFA, 0xFB, 0x06, 0x20, 0x3B, 0xFD, 0x05, 0x1D, 0x40}));
  // Left -100, right 60: 0xFB, 0x03; word 0xFB03 = -1277 as int16 -> 0x1B and
  // 1277 = 0x04FD: {20 1B FD 04}: 0x201B + 0xFD04 = 0x11D1F -> 0x1D1F.
  EXPECT_EQ(Vel2Packet(-100, 60, 20),
            Bytes({0xFA, 0xFB, 0x06, 0x20, 0x1B, 0xFD, 0x04, 0x1D, 0x1F}));
  double left = 0, right = 0;
  DecodeVel2(-1277, 20, &left, &right);
  EXPECT_DOUBLE_EQ(left, -100.0);
  EXPECT_DOUBLE_EQ(right, 60.0);
}

TEST(ArcosCommands, DecodeWhatTheRobotReceives) {
  std::string error;
  auto c = DecodeCommand(Bytes({0x0B, 0x1B, 0xC8, 0x00}), &error);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->number, cmd::kVel);
  EXPECT_EQ(c->arg, Command::Arg::kInt);
  EXPECT_EQ(c->value, -200);
  c = DecodeCommand(Bytes({0x0F, 0x2B, 0x02, 0x41, 0x42}), &error);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->text, "AB");
  c = DecodeCommand(Bytes({0x07}), &error);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->arg, Command::Arg::kNone);
  EXPECT_FALSE(DecodeCommand(Bytes({0x0B, 0x3B, 0x01}), &error));   // cut short
  EXPECT_FALSE(DecodeCommand(Bytes({0x0B, 0x99, 0x01, 0x00}), &error));  // unknown type
  EXPECT_NE(error.find("unknown argument type"), std::string::npos);
}

TEST(ArcosSync2, NameClassSubclass) {
  std::string error;
  const std::string data = Bytes({0x02}) + std::string("Ada\0Pioneer\0p3dx-sh\0", 20);
  const auto id = DecodeSync2Reply(data, &error);
  ASSERT_TRUE(id);
  EXPECT_EQ(id->name, "Ada");
  EXPECT_EQ(id->robot_class, "Pioneer");
  EXPECT_EQ(id->subclass, "p3dx-sh");
  EXPECT_FALSE(DecodeSync2Reply(Bytes({0x01}), &error));
}

// A standard SIP written byte by byte (26 data bytes):
//   32            type: motors stopped
//   23 81         XPOS 0x8123: bit 15 set on the wire, masked to 0x0123 = 291
//   FF 7F         YPOS 0x7FFF = 32767
//   00 04         THPOS 1024 (a quarter turn)
//   64 00 9C FF   L VEL 100, R VEL -100
//   7D            BATTERY 125 = 12.5 V
//   03 03         STALL_AND_BUMPERS 0x0303: left stall, rear bumper 0; right stall, front bumper 0
//   00 00         CONTROL
//   01 00         FLAGS: motors enabled
//   00            COMPASS
//   02            SONAR_COUNT, then (number, range): (3, 0x01F4 = 500), (12, 0x1388 = 5000)
std::string HandSip() {
  return Bytes({0x32, 0x23, 0x81, 0xFF, 0x7F, 0x00, 0x04, 0x64, 0x00, 0x9C, 0xFF, 0x7D, 0x03,
                0x03, 0x00, 0x00, 0x01, 0x00, 0x00, 0x02, 0x03, 0xF4, 0x01, 0x0C, 0x88, 0x13});
}

TEST(ArcosSip, DecodesTheStandardFields) {
  std::string error;
  const auto sip = DecodeSip(HandSip(), &error);
  ASSERT_TRUE(sip) << error;
  EXPECT_EQ(sip->type, kSipStopped);
  EXPECT_EQ(sip->x, 291);
  EXPECT_EQ(sip->y, 32767);
  EXPECT_EQ(sip->th, 1024);
  EXPECT_EQ(sip->left_vel, 100);
  EXPECT_EQ(sip->right_vel, -100);
  EXPECT_EQ(sip->battery, 125);
  EXPECT_TRUE(sip->left_stalled());
  EXPECT_TRUE(sip->right_stalled());
  EXPECT_EQ(sip->rear_bumpers(), 0x01);
  EXPECT_EQ(sip->front_bumpers(), 0x01);
  EXPECT_TRUE(sip->motors_enabled());
  ASSERT_EQ(sip->sonars.size(), 2u);
  EXPECT_EQ(sip->sonars[0].number, 3);
  EXPECT_EQ(sip->sonars[0].range, 500);
  EXPECT_EQ(sip->sonars[1].number, 12);
  EXPECT_EQ(sip->sonars[1].range, 5000);
  EXPECT_FALSE(sip->has_io);
  EXPECT_FALSE(sip->battery_x10);
  EXPECT_FALSE(sip->rot_vel_x10);
}

TEST(ArcosSip, ArcosBlocksAfterTheSonars) {
  // + analog port 00 00, analog 00, digin FF, digout 00, BATTERYX10 0x007E = 126
  //   (12.6 V), CHARGESTATE 00, ROTVEL 0xFEC5 = -315 (-31.5 deg/s), FAULTFLAGS 00 00,
  //   and one byte of a later block that is ignored.
  const std::string data = HandSip() + Bytes({0x00, 0x00, 0x00, 0xFF, 0x00, 0x7E, 0x00, 0x00,
                                              0xC5, 0xFE, 0x00, 0x00, 0x42});
  std::string error;
  const auto sip = DecodeSip(data, &error);
  ASSERT_TRUE(sip) << error;
  EXPECT_TRUE(sip->has_io);
  EXPECT_EQ(sip->digin, 0xFF);
  EXPECT_EQ(*sip->battery_x10, 126);
  EXPECT_EQ(*sip->charge_state, 0);
  EXPECT_EQ(*sip->rot_vel_x10, -315);
  EXPECT_EQ(*sip->fault_flags, 0);
}

TEST(ArcosSip, MovingTypeAndRejects) {
  std::string data = HandSip();
  data[0] = static_cast<char>(0x33);
  std::string error;
  auto sip = DecodeSip(data, &error);
  ASSERT_TRUE(sip);
  EXPECT_EQ(sip->type, kSipMoving);
  data[0] = static_cast<char>(0x20);  // a configuration-style packet, not a SIP
  EXPECT_FALSE(DecodeSip(data, &error));
  // Cut inside the sonar readings.
  EXPECT_FALSE(DecodeSip(HandSip().substr(0, 23), &error));
  EXPECT_NE(error.find("cut short"), std::string::npos);
  // Three sonars announced, readings for two: cut short as well.
  data = HandSip();
  data[19] = 3;
  EXPECT_FALSE(DecodeSip(data, &error));
}

TEST(ArcosSip, EncodeIsTheInverse) {
  std::string error;
  const auto sip = DecodeSip(HandSip(), &error);
  ASSERT_TRUE(sip);
  StandardSip s = *sip;
  s.x = 0x8123 & 0x7FFF;
  std::string expected = HandSip();
  expected[2] = 0x01;  // bit 15 is not sent back
  EXPECT_EQ(EncodeSip(s), expected);
}

// The hand SIP framed: length 26 + 2 = 28 = 0x1C; checksum over the 13 pairs
// 3223 81FF 7F00 0464 009C FF7D 0303 0000 0100 0002 03F4 010C 8813:
//   0x3223 + 0x81FF = 0xB422; + 0x7F00 = 0x13322 -> 0x3322; + 0x0464 = 0x3786;
//   + 0x009C = 0x3822; + 0xFF7D = 0x1379F -> 0x379F; + 0x0303 = 0x3AA2;
//   + 0x0000; + 0x0100 = 0x3BA2; + 0x0002 = 0x3BA4; + 0x03F4 = 0x3F98;
//   + 0x010C = 0x40A4; + 0x8813 = 0xC8B7.
std::string HandSipPacket() { return Bytes({0xFA, 0xFB, 0x1C}) + HandSip() + Bytes({0xC8, 0xB7}); }

TEST(ArcosFramer, FindsPacketsInAByteStream) {
  EXPECT_EQ(EncodePacket(HandSip()), HandSipPacket());
  PacketFramer framer;
  const auto t = PacketFramer::Clock::now();
  // Garbage, a packet split in two reads, then SYNC1.
  framer.Feed(Bytes({0x13, 0xFA, 0x00}) + HandSipPacket().substr(0, 10), t);
  std::string data;
  EXPECT_FALSE(framer.Next(&data, t));
  framer.Feed(HandSipPacket().substr(10) + CommandPacket(cmd::kSync1), t);
  ASSERT_TRUE(framer.Next(&data, t));
  EXPECT_EQ(data, HandSip());
  ASSERT_TRUE(framer.Next(&data, t));
  EXPECT_EQ(data, Bytes({0x01}));
  EXPECT_FALSE(framer.Next(&data, t));
  EXPECT_EQ(framer.counters().packets, 2);
  EXPECT_EQ(framer.counters().skipped_bytes, 3);
}

TEST(ArcosFramer, DropsABadChecksumAndKeepsTheNext) {
  PacketFramer framer;
  const auto t = PacketFramer::Clock::now();
  std::string bad = HandSipPacket();
  bad.back() = static_cast<char>(0xB8);
  framer.Feed(bad + HandSipPacket(), t);
  std::string data;
  ASSERT_TRUE(framer.Next(&data, t));
  EXPECT_EQ(data, HandSip());
  EXPECT_EQ(framer.counters().bad_checksum, 1);
  EXPECT_EQ(framer.counters().packets, 1);
}

TEST(ArcosFramer, TruncatedPacketDoesNotSwallowTheNext) {
  PacketFramer framer(std::chrono::milliseconds(200));
  const auto t = PacketFramer::Clock::now();
  // The first half of a SIP, then a whole SIP: the cut one claims 28 bytes,
  // which include the next packet's header; its checksum fails and the
  // search restarts inside it.
  framer.Feed(HandSipPacket().substr(0, 15) + HandSipPacket(), t);
  std::string data;
  ASSERT_TRUE(framer.Next(&data, t));
  EXPECT_EQ(data, HandSip());
  EXPECT_FALSE(framer.Next(&data, t));
  // A cut packet followed by silence is dropped after the stall time.
  framer.Feed(HandSipPacket().substr(0, 15), t);
  EXPECT_FALSE(framer.Next(&data, t + std::chrono::milliseconds(100)));
  EXPECT_FALSE(framer.Next(&data, t + std::chrono::milliseconds(300)));
  EXPECT_EQ(framer.counters().truncated, 1);
  framer.Feed(HandSipPacket(), t + std::chrono::milliseconds(300));
  ASSERT_TRUE(framer.Next(&data, t + std::chrono::milliseconds(300)));
  EXPECT_EQ(framer.counters().packets, 2);
}

TEST(ArcosFramer, TruncatedPacketsInARowAreEachDropped) {
  PacketFramer framer(std::chrono::milliseconds(200));
  auto t = PacketFramer::Clock::now();
  std::string data;
  int good = 0;
  // Five SIPs cut in half, 100 ms apart, then a whole one: each half claims
  // the bytes of the next one and fails its checksum.
  for (int i = 0; i < 6; ++i) {
    const std::string packet = HandSipPacket();
    framer.Feed(i < 5 ? packet.substr(0, packet.size() / 2) : packet, t);
    while (framer.Next(&data, t)) ++good;
    t += std::chrono::milliseconds(100);
  }
  EXPECT_EQ(good, 1);
  EXPECT_EQ(framer.counters().bad_checksum + framer.counters().truncated, 5);
}

TEST(ArcosFramer, RejectsLengthsBelowThree) {
  PacketFramer framer;
  const auto t = PacketFramer::Clock::now();
  framer.Feed(Bytes({0xFA, 0xFB, 0x02, 0xFA, 0xFB, 0x00}) + CommandPacket(cmd::kSync2), t);
  std::string data;
  ASSERT_TRUE(framer.Next(&data, t));
  EXPECT_EQ(data, Bytes({0x02}));
  EXPECT_EQ(framer.counters().bad_length, 2);
}

}  // namespace
}  // namespace arcos
}  // namespace bayes_imitation
