#include "bayes_imitation/arcos/arcos_codec.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bayes_imitation {
namespace arcos {
namespace {

uint8_t Byte(std::string_view data, size_t i) { return static_cast<uint8_t>(data[i]); }

void PutU16(std::string* out, uint16_t value) {
  out->push_back(static_cast<char>(value & 0xFF));  // little-endian, as ARCOS
  out->push_back(static_cast<char>(value >> 8));
}

// Reads little-endian fields from a packet's data, remembering a short read.
class Reader {
 public:
  explicit Reader(std::string_view data) : data_(data) {}
  size_t remaining() const { return pos_ <= data_.size() ? data_.size() - pos_ : 0; }
  bool ok() const { return ok_; }
  uint8_t U8() {
    if (remaining() < 1) return Fail();
    return Byte(data_, pos_++);
  }
  uint16_t U16() {
    if (remaining() < 2) return Fail();
    const uint16_t v = static_cast<uint16_t>(Byte(data_, pos_) | (Byte(data_, pos_ + 1) << 8));
    pos_ += 2;
    return v;
  }
  int16_t S16() { return static_cast<int16_t>(U16()); }

 private:
  uint8_t Fail() {
    ok_ = false;
    pos_ = data_.size();
    return 0;
  }
  std::string_view data_;
  size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace

uint16_t Checksum(std::string_view data) {
  uint16_t c = 0;
  size_t i = 0;
  for (; i + 1 < data.size(); i += 2) {
    c = static_cast<uint16_t>(c + ((Byte(data, i) << 8) | Byte(data, i + 1)));
  }
  if (i < data.size()) c ^= Byte(data, i);
  return c;
}

std::string EncodePacket(std::string_view data) {
  if (data.empty() || data.size() > kMaxPayload) {
    throw std::invalid_argument("ARCOS packet data must hold 1.." + std::to_string(kMaxPayload) +
                                " bytes, got " + std::to_string(data.size()));
  }
  std::string out;
  out.reserve(data.size() + 5);
  out.push_back(static_cast<char>(kHeader1));
  out.push_back(static_cast<char>(kHeader2));
  out.push_back(static_cast<char>(data.size() + 2));
  out.append(data);
  const uint16_t sum = Checksum(data);
  out.push_back(static_cast<char>(sum >> 8));  // checksum: high byte first
  out.push_back(static_cast<char>(sum & 0xFF));
  return out;
}

std::string CommandPacket(uint8_t command) {
  return EncodePacket(std::string(1, static_cast<char>(command)));
}

std::string IntCommandPacket(uint8_t command, int value) {
  value = std::clamp(value, -32767, 32767);
  std::string data(1, static_cast<char>(command));
  data.push_back(static_cast<char>(value >= 0 ? kArgInt : kArgNegInt));
  PutU16(&data, static_cast<uint16_t>(std::abs(value)));
  return EncodePacket(data);
}

std::string StringCommandPacket(uint8_t command, std::string_view text) {
  if (text.size() > kMaxPayload - 3) {
    throw std::invalid_argument("ARCOS string argument longer than 197 bytes");
  }
  std::string data(1, static_cast<char>(command));
  data.push_back(static_cast<char>(kArgString));
  data.push_back(static_cast<char>(text.size()));
  data.append(text);
  return EncodePacket(data);
}

std::string Vel2Packet(double left_mm_s, double right_mm_s, double vel2_divisor) {
  auto unit = [vel2_divisor](double v) {
    return static_cast<int>(std::clamp(std::lround(v / vel2_divisor), -128L, 127L));
  };
  const uint16_t word =
      static_cast<uint16_t>(((unit(left_mm_s) & 0xFF) << 8) | (unit(right_mm_s) & 0xFF));
  return IntCommandPacket(cmd::kVel2, static_cast<int16_t>(word));
}

void DecodeVel2(int value, double vel2_divisor, double* left_mm_s, double* right_mm_s) {
  const uint16_t word = static_cast<uint16_t>(value);  // the two's complement bits
  *left_mm_s = static_cast<int8_t>(word >> 8) * vel2_divisor;
  *right_mm_s = static_cast<int8_t>(word & 0xFF) * vel2_divisor;
}

std::optional<Command> DecodeCommand(std::string_view data, std::string* error) {
  if (data.empty()) {
    *error = "empty command packet";
    return std::nullopt;
  }
  Command c;
  c.number = Byte(data, 0);
  if (data.size() == 1) return c;
  const uint8_t type = Byte(data, 1);
  if (type == kArgInt || type == kArgNegInt) {
    if (data.size() < 4) {
      *error = "command " + std::to_string(c.number) + ": integer argument cut short";
      return std::nullopt;
    }
    const int magnitude = Byte(data, 2) | (Byte(data, 3) << 8);
    c.arg = Command::Arg::kInt;
    c.value = type == kArgInt ? magnitude : -magnitude;
    return c;
  }
  if (type == kArgString) {
    if (data.size() < 3 || data.size() < 3u + Byte(data, 2)) {
      *error = "command " + std::to_string(c.number) + ": string argument cut short";
      return std::nullopt;
    }
    c.arg = Command::Arg::kString;
    c.text = std::string(data.substr(3, Byte(data, 2)));
    return c;
  }
  *error = "command " + std::to_string(c.number) + ": unknown argument type " +
           std::to_string(type);
  return std::nullopt;
}

std::optional<RobotIdentity> DecodeSync2Reply(std::string_view data, std::string* error) {
  if (data.empty() || Byte(data, 0) != cmd::kSync2) {
    *error = "not a SYNC2 reply";
    return std::nullopt;
  }
  RobotIdentity id;
  std::string* fields[] = {&id.name, &id.robot_class, &id.subclass};
  size_t pos = 1;
  for (std::string* field : fields) {
    // A missing terminator ends the string at the packet's end (as ARIA's bufToStr).
    const size_t end = std::min(data.find('\0', pos), data.size());
    if (pos > data.size()) break;
    *field = std::string(data.substr(pos, end - pos));
    pos = end + 1;
  }
  return id;
}

std::string EncodeSync2Reply(const RobotIdentity& identity) {
  std::string data(1, static_cast<char>(cmd::kSync2));
  for (const std::string* s : {&identity.name, &identity.robot_class, &identity.subclass}) {
    data.append(*s);
    data.push_back('\0');
  }
  return data;
}

std::optional<StandardSip> DecodeSip(std::string_view data, std::string* error) {
  Reader r(data);
  StandardSip sip;
  sip.type = r.U8();
  if (!r.ok() || !IsStandardSip(sip.type)) {
    *error = "not a standard SIP (type " + std::to_string(sip.type) + ")";
    return std::nullopt;
  }
  sip.x = r.U16() & 0x7FFF;  // ARIA masks the position counters to 15 bits
  sip.y = r.U16() & 0x7FFF;
  sip.th = r.S16();
  sip.left_vel = r.S16();
  sip.right_vel = r.S16();
  sip.battery = r.U8();
  sip.stall_bumpers = r.U16();
  sip.control = r.S16();
  sip.flags = r.U16();
  sip.compass = r.U8();
  const int count = r.U8();
  for (int i = 0; i < count && r.ok(); ++i) {
    SonarReading s;
    s.number = r.U8();
    s.range = r.U16();
    sip.sonars.push_back(s);
  }
  if (!r.ok()) {
    *error = "SIP cut short (" + std::to_string(data.size()) + " bytes)";
    return std::nullopt;
  }
  // Each later block is read only when bytes remain (as processMotorPacket).
  if (r.remaining() > 0) {
    sip.analog_port = r.U16();
    sip.analog = r.U8();
    sip.digin = r.U8();
    sip.digout = r.U8();
    sip.has_io = true;
  }
  if (r.ok() && r.remaining() > 0) sip.battery_x10 = r.U16();
  if (r.ok() && r.remaining() > 0) sip.charge_state = r.U8();
  if (r.ok() && r.remaining() > 0) sip.rot_vel_x10 = r.S16();
  if (r.ok() && r.remaining() > 0) sip.fault_flags = r.U16();
  if (!r.ok()) {
    *error = "SIP cut short in its ARCOS blocks (" + std::to_string(data.size()) + " bytes)";
    return std::nullopt;
  }
  return sip;
}

std::string EncodeSip(const StandardSip& sip) {
  std::string d(1, static_cast<char>(sip.type));
  PutU16(&d, sip.x & 0x7FFF);
  PutU16(&d, sip.y & 0x7FFF);
  PutU16(&d, static_cast<uint16_t>(sip.th));
  PutU16(&d, static_cast<uint16_t>(sip.left_vel));
  PutU16(&d, static_cast<uint16_t>(sip.right_vel));
  d.push_back(static_cast<char>(sip.battery));
  PutU16(&d, sip.stall_bumpers);
  PutU16(&d, static_cast<uint16_t>(sip.control));
  PutU16(&d, sip.flags);
  d.push_back(static_cast<char>(sip.compass));
  d.push_back(static_cast<char>(sip.sonars.size()));
  for (const SonarReading& s : sip.sonars) {
    d.push_back(static_cast<char>(s.number));
    PutU16(&d, s.range);
  }
  // The optional blocks in order; one that is unset ends the packet.
  if (!sip.has_io) return d;
  PutU16(&d, sip.analog_port);
  d.push_back(static_cast<char>(sip.analog));
  d.push_back(static_cast<char>(sip.digin));
  d.push_back(static_cast<char>(sip.digout));
  if (!sip.battery_x10) return d;
  PutU16(&d, *sip.battery_x10);
  if (!sip.charge_state) return d;
  d.push_back(static_cast<char>(*sip.charge_state));
  if (!sip.rot_vel_x10) return d;
  PutU16(&d, static_cast<uint16_t>(*sip.rot_vel_x10));
  if (!sip.fault_flags) return d;
  PutU16(&d, *sip.fault_flags);
  return d;
}

void PacketFramer::Feed(std::string_view bytes, Clock::time_point now) {
  if (bytes.empty()) return;
  buffer_.append(bytes);
  last_byte_ = now;
  // A stream of garbage never grows the buffer past a few packets.
  if (buffer_.size() > 16 * 1024) Skip(buffer_.size() - 1024);
}

void PacketFramer::Skip(size_t bytes) {
  bytes = std::min(bytes, buffer_.size());
  counters_.skipped_bytes += static_cast<int64_t>(bytes);
  buffer_.erase(0, bytes);
}

void PacketFramer::Clear() { buffer_.clear(); }

bool PacketFramer::Next(std::string* data, Clock::time_point now) {
  for (;;) {
    // Find the header: everything before it is garbage.
    size_t start = 0;
    while (start < buffer_.size() &&
           !(Byte(buffer_, start) == kHeader1 &&
             (start + 1 == buffer_.size() || Byte(buffer_, start + 1) == kHeader2))) {
      ++start;
    }
    Skip(start);
    if (buffer_.size() < 3) {
      if (!buffer_.empty() && now - last_byte_ > stall_) {
        ++counters_.truncated;
        Skip(buffer_.size());
      }
      return false;
    }
    const size_t length = Byte(buffer_, 2);
    if (length < 3) {  // one data byte and the checksum at least
      ++counters_.bad_length;
      Skip(1);
      continue;
    }
    if (buffer_.size() < 3 + length) {
      if (now - last_byte_ <= stall_) return false;  // the rest may still come
      ++counters_.truncated;
      Skip(1);  // maybe a whole packet starts inside it
      continue;
    }
    const std::string_view body(buffer_.data() + 3, length - 2);
    const uint16_t sent =
        static_cast<uint16_t>((Byte(buffer_, 1 + length) << 8) | Byte(buffer_, 2 + length));
    if (Checksum(body) != sent) {
      ++counters_.bad_checksum;
      Skip(1);
      continue;
    }
    data->assign(body);
    buffer_.erase(0, 3 + length);
    ++counters_.packets;
    return true;
  }
}

}  // namespace arcos
}  // namespace bayes_imitation
