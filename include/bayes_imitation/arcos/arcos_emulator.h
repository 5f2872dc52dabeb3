#ifndef BAYES_IMITATION_ARCOS_ARCOS_EMULATOR_H_
#define BAYES_IMITATION_ARCOS_ARCOS_EMULATOR_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "bayes_imitation/arcos/arcos_codec.h"
#include "bayes_imitation/arcos/arcos_params.h"
#include "bayes_imitation/arcos/robot_world.h"
#include "bayes_imitation/core/io/robot_params.h"
#include "bayes_imitation/serial/emulator_control.h"
#include "bayes_imitation/serial/pseudo_terminal.h"

namespace bayes_imitation {
namespace arcos {

struct ArcosEmulatorOptions {
  std::string link_path;   // symlink to the pty slave, re-pointed after a replug
  std::string name = "bayes_imitation";  // SYNC2 reply's robot name
  ArcosParams params;      // conversion factors, class, subclass, sonar ring
  RobotParams robot;       // the firmware's top velocities and accelerations
  double sip_period_s = 0.1;   // ARCOS sends a SIP every 100 ms
  double watchdog_s = 2.0;     // no packet for this long while open: stop
  int sonars_per_sip = 8;      // readings per SIP, going round the ring
  // The blocks ARCOS adds after the sonars (I/O, BATTERYX10, ROTVEL, ...);
  // false: a SIP as older P2OS firmware sends it.
  bool arcos_blocks = true;
  // Raw counters at boot, to try the wrap-around (a robot's counters start anywhere).
  uint16_t boot_x = 0, boot_y = 0;
  int16_t boot_th = 0;
  double battery_v = 12.5;
  std::function<void(const std::string& slave_path)> on_device;
  // Called in the emulator thread for every command packet it accepts
  // (tests time the driver with it).
  std::function<void(const Command& command)> on_command;
};

// Faults injected on command, as urg_emulator's (serial/emulator_control.h):
// kBadChecksum, kTruncated: the next N SIPs carry a wrong checksum / are cut
// in half; kGarbage: N garbage bytes before the next SIP; kSilence: no SIPs,
// all input lost, for N seconds; kDisconnect: the device disappears for N
// seconds, the robot stays open.
using ArcosFault = serial::LinkFault;

// What the emulated firmware has done, for tests and the control output.
struct ArcosEmulatorCounters {
  int64_t sips = 0;
  int64_t commands = 0;
  int64_t bad_packets = 0;       // checksum or argument errors in what it received
  int64_t watchdog_stops = 0;
  int64_t devices = 0;           // pseudo-terminals created
  int64_t opens = 0;
  int64_t closes = 0;
  bool open = false;
  bool motors_enabled = false;
  double commanded_vel_mm_s = 0.0;  // the last VEL / RVEL / VEL2 in force (0 after the watchdog)
  double commanded_rot_deg_s = 0.0;
  double target_vel_mm_s = 0.0;  // what the motors aim at
  double target_rot_deg_s = 0.0;
  double max_vel_mm_s = 0.0;     // SETV / SETRV in force
  double max_rot_deg_s = 0.0;
  double trans_accel_mm_s2 = 0.0, trans_decel_mm_s2 = 0.0;  // SETA in force
  double rot_accel_deg_s2 = 0.0, rot_decel_deg_s2 = 0.0;    // SETRA in force
};

// A Pioneer P3-DX's ARCOS firmware on a pseudo-terminal (like MobileSim for
// ARIA): answers SYNC0..2, OPEN, CLOSE, PULSE, ENABLE, SETO, VEL, RVEL, VEL2,
// SETV, SETRV, SETA, SETRA; drives the RobotWorld's P3-DX within the robot
// file's limits; sends SIPs every sip_period_s with the stall bits on a bump;
// stops on its own watchdog; injects faults on command.
class ArcosEmulator {
 public:
  // `world` must outlive the emulator.
  ArcosEmulator(ArcosEmulatorOptions options, RobotWorld* world);
  ~ArcosEmulator();
  ArcosEmulator(const ArcosEmulator&) = delete;
  ArcosEmulator& operator=(const ArcosEmulator&) = delete;

  bool Start(std::string* error);
  void Stop();

  std::string SlavePath() const;
  void InjectFault(ArcosFault fault, double amount);
  // "bad_checksum [N]", "truncate [N]", "garbage [N]", "silence [S]",
  // "disconnect [S]"; false with a message if the line is not one.
  bool ApplyControlCommand(const std::string& line, std::string* message);
  ArcosEmulatorCounters Counters() const;

 private:
  using Clock = std::chrono::steady_clock;

  void Run();
  void HandlePacket(const std::string& data, Clock::time_point now);
  void SendSip(Clock::time_point now);
  void Send(const std::string& bytes);
  void UpdateMotors(Clock::time_point now);
  void Close();
  bool WaitFor(double seconds);

  const ArcosEmulatorOptions options_;
  RobotWorld* world_;
  serial::PseudoTerminal pty_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;  // guards the counters, faults and pty path
  std::condition_variable wake_;
  ArcosEmulatorCounters counters_;
  std::string slave_path_;
  serial::PendingFaults faults_;
  int64_t decode_errors_ = 0;

  // Firmware state (emulator thread only).
  PacketFramer framer_;
  int sync_state_ = 0;  // 0: waiting for SYNC0, 1: SYNC1, 2: SYNC2, 3: waiting for OPEN
  Clock::time_point last_packet_;
  Clock::time_point next_sip_;
  Clock::time_point silent_until_;
  bool watchdog_tripped_ = false;
  double cmd_vel_ = 0.0, cmd_rot_ = 0.0;  // commanded, before the ramp
  double ramp_vel_ = 0.0, ramp_rot_ = 0.0;  // after SETA / SETRA
  Clock::time_point last_ramp_;
  int next_sonar_ = 0;
  uint16_t x_offset_ = 0, y_offset_ = 0;
  int th_offset_ = 0;
};

}  // namespace arcos
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ARCOS_ARCOS_EMULATOR_H_
