// The ARCOS packet codec (P3-DX base, issue 14) on any bytes: the framer
// splits them into packets in random-sized pieces, each packet is decoded as
// a command, a SIP and a SYNC2 reply; and the round trips the driver and the
// emulator rely on: a decoded SIP or SYNC2 reply encodes back to a packet
// that decodes to the same fields, and every packet the framer delivers has
// a checksum that matches its data.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "bayes_imitation/arcos/arcos_codec.h"
#include "fuzz_util.h"

using namespace bayes_imitation;
using namespace bayes_imitation::arcos;

namespace {

bool SameSip(const StandardSip& a, const StandardSip& b) {
  if (a.sonars.size() != b.sonars.size()) return false;
  for (size_t i = 0; i < a.sonars.size(); ++i) {
    if (a.sonars[i].number != b.sonars[i].number || a.sonars[i].range != b.sonars[i].range) return false;
  }
  return a.type == b.type && a.x == b.x && a.y == b.y && a.th == b.th && a.left_vel == b.left_vel &&
         a.right_vel == b.right_vel && a.battery == b.battery && a.stall_bumpers == b.stall_bumpers &&
         a.control == b.control && a.flags == b.flags && a.compass == b.compass && a.has_io == b.has_io &&
         a.analog_port == b.analog_port && a.analog == b.analog && a.digin == b.digin && a.digout == b.digout &&
         a.battery_x10 == b.battery_x10 && a.charge_state == b.charge_state && a.rot_vel_x10 == b.rot_vel_x10 &&
         a.fault_flags == b.fault_flags;
}

void CheckPacketData(const std::string& data) {
  std::string error;
  DecodeCommand(data, &error);
  if (const auto sip = DecodeSip(data, &error)) {
    const std::string again = EncodeSip(*sip);
    const auto reread = DecodeSip(again, &error);
    if (!reread || !SameSip(*sip, *reread)) fuzz::Broken("a decoded SIP does not encode back to itself: " + error);
  }
  if (const auto identity = DecodeSync2Reply(data, &error)) {
    const auto reread = DecodeSync2Reply(EncodeSync2Reply(*identity), &error);
    if (!reread || reread->name != identity->name || reread->robot_class != identity->robot_class ||
        reread->subclass != identity->subclass) {
      fuzz::Broken("a decoded SYNC2 reply does not encode back to itself");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* bytes, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(bytes), size);
  // The input as one packet's data.
  CheckPacketData(std::string(input));
  if (!input.empty() && input.size() <= 200) {
    const std::string packet = EncodePacket(input);
    PacketFramer framer;
    const auto now = PacketFramer::Clock::time_point() + std::chrono::seconds(1);
    framer.Feed(packet, now);
    std::string data;
    if (!framer.Next(&data, now) || data != input) fuzz::Broken("an encoded packet does not frame back to its data");
  }

  // The input as a byte stream, fed in pieces whose sizes come from the
  // input, with time passing (truncated packets are dropped after 200 ms).
  PacketFramer framer;
  auto now = PacketFramer::Clock::time_point() + std::chrono::seconds(1);
  size_t at = 0;
  std::string data;
  while (at < input.size()) {
    const size_t piece = 1 + static_cast<uint8_t>(input[at]) % 64;
    framer.Feed(input.substr(at, piece), now);
    at = std::min(at + piece, input.size());
    now += std::chrono::milliseconds(static_cast<uint8_t>(input[at - 1]) * 2);
    while (framer.Next(&data, now)) {
      if (data.empty()) fuzz::Broken("the framer delivered an empty packet");
      CheckPacketData(data);
    }
  }
  const PacketFramer::Counters& c = framer.counters();
  if (c.packets < 0 || c.bad_checksum < 0 || c.truncated < 0 || c.skipped_bytes < 0) fuzz::Broken("negative counter");
  return 0;
}
