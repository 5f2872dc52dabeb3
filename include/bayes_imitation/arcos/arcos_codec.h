#ifndef BAYES_IMITATION_ARCOS_ARCOS_CODEC_H_
#define BAYES_IMITATION_ARCOS_ARCOS_CODEC_H_

// The client protocol of the Pioneer's ARCOS (P2OS) firmware, as ARIA's
// ArRobotPacket / ArRobotPacketSender / ArRobot::processMotorPacket and the
// p2os driver speak it. Byte layouts and their sources: docs/arcos_protocol.md.
// Pure functions on bytes: no I/O, no clock of its own.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bayes_imitation {
namespace arcos {

// Packet header and the argument type bytes (ArRobotPacketSender.h).
constexpr uint8_t kHeader1 = 0xFA;
constexpr uint8_t kHeader2 = 0xFB;
constexpr uint8_t kArgInt = 0x3B;        // positive integer (2 bytes, little-endian)
constexpr uint8_t kArgNegInt = 0x1B;     // negative integer: its absolute value follows
constexpr uint8_t kArgString = 0x2B;     // length byte, then the characters
constexpr size_t kMaxPayload = 200;      // ARIA's limit for one packet's data

// Client command numbers (ArCommands.h). SYNC0..2 share numbers with
// PULSE, OPEN and CLOSE: the robot tells them apart by its state.
namespace cmd {
constexpr uint8_t kSync0 = 0;
constexpr uint8_t kSync1 = 1;
constexpr uint8_t kSync2 = 2;
constexpr uint8_t kPulse = 0;
constexpr uint8_t kOpen = 1;
constexpr uint8_t kClose = 2;
constexpr uint8_t kEnable = 4;   // int: 1 enables, 0 disables the motors
constexpr uint8_t kSetA = 5;     // int: translational accel (+) or decel (-), mm/s^2
constexpr uint8_t kSetV = 6;     // int: maximum translational velocity, mm/s
constexpr uint8_t kSetO = 7;     // none: reset the odometry origin to 0, 0, 0
constexpr uint8_t kSetRV = 10;   // int: maximum rotational velocity, deg/s
constexpr uint8_t kVel = 11;     // int: translational velocity, mm/s
constexpr uint8_t kRVel = 21;    // int: rotational velocity, deg/s
constexpr uint8_t kSetRA = 23;   // int: rotational accel (+) or decel (-), deg/s^2
constexpr uint8_t kVel2 = 32;    // int: left wheel in the high byte, right in the low byte
}  // namespace cmd

// Server information packet types: 0x32 with the motors stopped, 0x33 while
// the robot moves (ArRobot::processMotorPacket accepts exactly these two).
constexpr uint8_t kSipStopped = 0x32;
constexpr uint8_t kSipMoving = 0x33;
inline bool IsStandardSip(uint8_t id) { return id == kSipStopped || id == kSipMoving; }

// The checksum of a packet's data bytes (id and arguments, without header,
// length and checksum): the sum of big-endian byte pairs modulo 2^16, an odd
// last byte XORed into the low byte (ArRobotPacket::calcCheckSum).
uint16_t Checksum(std::string_view data);

// A whole packet: 0xFA 0xFB, length (data + 2 checksum bytes), the data, the
// checksum high byte first. `data` must hold 1..kMaxPayload bytes.
std::string EncodePacket(std::string_view data);

// Packets of one client command: without argument, with an integer (clamped
// to the 16-bit range ARIA's comInt sends), with a string (at most 199 bytes).
std::string CommandPacket(uint8_t command);
std::string IntCommandPacket(uint8_t command, int value);
std::string StringCommandPacket(uint8_t command, std::string_view text);

// VEL2: each wheel's velocity in units of `vel2_divisor` mm/s, left in the
// high byte and right in the low byte (each clamped to -128..127), sent as
// ARIA's com2Bytes does: the 16-bit word as a signed integer argument.
std::string Vel2Packet(double left_mm_s, double right_mm_s, double vel2_divisor);

// A client command as the robot receives it (for the emulator).
struct Command {
  enum class Arg { kNone, kInt, kString };
  uint8_t number = 0;
  Arg arg = Arg::kNone;
  int value = 0;     // kInt: signed value
  std::string text;  // kString
};
// Parses a packet's data into a command; nullopt with a message if the
// argument type is unknown or the argument is cut short.
std::optional<Command> DecodeCommand(std::string_view data, std::string* error);

// VEL2's argument split back into wheel velocities (mm/s).
void DecodeVel2(int value, double vel2_divisor, double* left_mm_s, double* right_mm_s);

// The SYNC2 reply: the robot's name, class and subclass, NUL-terminated
// strings after the id byte 2 (ArRobot::asyncConnectHandler).
struct RobotIdentity {
  std::string name;
  std::string robot_class;
  std::string subclass;
};
std::optional<RobotIdentity> DecodeSync2Reply(std::string_view data, std::string* error);
std::string EncodeSync2Reply(const RobotIdentity& identity);  // data bytes, for the emulator

// One sonar reading of a SIP: transducer number and raw range.
struct SonarReading {
  int number = 0;
  uint16_t range = 0;  // robot units; mm = range * RangeConvFactor
};

// The standard SIP in robot units (ArRobot::processMotorPacket's order).
struct StandardSip {
  uint8_t type = kSipStopped;
  uint16_t x = 0;            // 15-bit position counters (bit 15 masked off)
  uint16_t y = 0;
  int16_t th = 0;            // heading, angular units (4096 a turn)
  int16_t left_vel = 0;      // wheel velocities, robot units (x VelConvFactor = mm/s)
  int16_t right_vel = 0;
  uint8_t battery = 0;       // tenths of a volt
  uint16_t stall_bumpers = 0;  // bit 0 left stall, 1..7 rear bumpers; bit 8 right stall, 9..15 front
  int16_t control = 0;       // heading setpoint, angular units
  uint16_t flags = 0;        // bit 0: motors enabled; bits 1..4 sonar arrays
  uint8_t compass = 0;       // 2 degrees per unit
  std::vector<SonarReading> sonars;  // the readings new in this cycle
  // ARCOS adds these after the sonars; an older firmware stops before them.
  bool has_io = false;       // analog port selector (2), analog, digin, digout
  uint16_t analog_port = 0;
  uint8_t analog = 0, digin = 0, digout = 0;
  std::optional<uint16_t> battery_x10;  // volts x 10, the more precise battery reading
  std::optional<uint8_t> charge_state;
  std::optional<int16_t> rot_vel_x10;   // deg/s x 10, measured by the firmware
  std::optional<uint16_t> fault_flags;

  bool motors_enabled() const { return flags & 0x1; }
  bool left_stalled() const { return stall_bumpers & 0x1; }
  bool right_stalled() const { return stall_bumpers & 0x100; }
  uint8_t rear_bumpers() const { return (stall_bumpers >> 1) & 0x7F; }
  uint8_t front_bumpers() const { return (stall_bumpers >> 9) & 0x7F; }
};

// Decodes a standard SIP from a packet's data (starting with its type byte);
// nullopt with a message if it is not one or is cut short. Bytes after the
// fault flags (newer firmware) are ignored.
std::optional<StandardSip> DecodeSip(std::string_view data, std::string* error);
// The data bytes of a SIP (for the emulator): the optional blocks that are set.
std::string EncodeSip(const StandardSip& sip);

// Splits a byte stream into packets, as ArRobotPacketReceiver does, but
// resynchronises byte by byte: after a bad checksum the search for 0xFA 0xFB
// restarts one byte after the bad packet's header, so a packet swallowed by
// a truncated one before it is still found.
class PacketFramer {
 public:
  using Clock = std::chrono::steady_clock;

  struct Counters {
    int64_t packets = 0;       // delivered with a good checksum
    int64_t bad_checksum = 0;  // dropped: checksum mismatch
    int64_t truncated = 0;     // dropped: the rest never came within the stall time
    int64_t bad_length = 0;    // dropped: length byte below 3
    int64_t skipped_bytes = 0;  // bytes outside any packet (garbage, resync)
  };

  // A packet whose bytes stop for longer than `stall` is dropped as truncated.
  explicit PacketFramer(Clock::duration stall = std::chrono::milliseconds(200)) : stall_(stall) {}

  // Adds received bytes (arrived at `now`).
  void Feed(std::string_view bytes, Clock::time_point now);
  // The data bytes of the next complete packet with a good checksum; false if
  // none is complete yet. Drops what is bad on the way, counted.
  bool Next(std::string* data, Clock::time_point now);
  // Forgets everything buffered (after a reconnect).
  void Clear();

  const Counters& counters() const { return counters_; }

 private:
  void Skip(size_t bytes);

  const Clock::duration stall_;
  std::string buffer_;
  Clock::time_point last_byte_;
  Counters counters_;
};

}  // namespace arcos
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ARCOS_ARCOS_CODEC_H_
