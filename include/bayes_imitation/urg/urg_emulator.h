#ifndef BAYES_IMITATION_URG_URG_EMULATOR_H_
#define BAYES_IMITATION_URG_URG_EMULATOR_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bayes_imitation/serial/emulator_control.h"
#include "bayes_imitation/serial/pseudo_terminal.h"
#include "bayes_imitation/urg/scip_codec.h"

namespace bayes_imitation {
namespace urg {

// How the emulated URG behaves.
struct UrgEmulatorOptions {
  // If set, a symlink to the pseudo-terminal's slave, re-pointed after every
  // replug so a driver can keep using one path (like /dev/ttyACM0).
  std::string link_path;
  bool boot_in_scip1 = false;  // answer "E" until SCIP2.0 is sent, like a factory URG-04LX
  bool vv_quirks = false;      // extra VV line and a wrong SERI checksum, like some units
  double scan_period_s = 0.1;  // 600 rpm
  // Called with the slave path every time the device appears.
  std::function<void(const std::string& slave_path)> on_device;
  // Range in mm at each step 0..kMaxStep; empty: the fixed room (SceneRangeMm).
  std::vector<uint32_t> scene_mm;
  // If set, called for every scan instead (kMaxStep + 1 ranges): a moving
  // robot's view, e.g. the world arcos_emulator shares with its base.
  std::function<std::vector<uint32_t>()> scene_source;
};

// Faults the emulator injects on command (serial/emulator_control.h):
// kBadChecksum, kTruncated: the next N scans carry a data line with a wrong
// checksum / cut in half; kGarbage: N lines of garbage (with an empty line)
// before the next scan; kSilence: no replies and no scans for N seconds,
// commands are lost; kDisconnect: the device disappears for N seconds, then
// a new one appears.
using UrgFault = serial::LinkFault;

// A Hokuyo URG-04LX on a pseudo-terminal (posix_openpt) that answers SCIP 2.0
// (VV, PP, II, BM, QT, RS, MD/MS, GD/GS, TM0/1/2, SS, SCIP2.0) with scans of a
// fixed room or a simulator world.
class UrgEmulator {
 public:
  explicit UrgEmulator(UrgEmulatorOptions options);
  ~UrgEmulator();

  UrgEmulator(const UrgEmulator&) = delete;
  UrgEmulator& operator=(const UrgEmulator&) = delete;

  // Creates the pseudo-terminal and starts answering; false with a message.
  bool Start(std::string* error);
  // Stops, closes the device and removes the symlink.
  void Stop();

  // Path of the current slave device ("" while unplugged).
  std::string SlavePath() const;

  // Injects a fault; `amount` is a count of scans/lines or a duration in
  // seconds (silence, disconnect).
  void InjectFault(UrgFault fault, double amount);
  // Parses a control line ("bad_checksum [N]", "truncate [N]", "garbage [N]",
  // "silence SECONDS", "disconnect SECONDS") and injects it; false with a
  // message if the line is not a command.
  bool ApplyControlCommand(const std::string& line, std::string* message);

  int64_t scans_sent() const { return scans_sent_; }
  int64_t devices_created() const { return devices_created_; }

  // The fixed scene: the range in mm the emulator reports at `step` (a
  // rectangular room, walls 2000 mm ahead, 800 mm behind, 1500 mm left and
  // 1200 mm right, with a black patch at steps 250..254 that reads error code 1).
  static uint32_t SceneRangeMm(int step);
  // PP of a URG-04LX.
  static UrgParameters Parameters();

  // Last step that can be requested (URG-04LX: 768).
  static constexpr int kMaxStep = 768;

 private:
  using Clock = std::chrono::steady_clock;

  bool OpenDevice(std::string* error);
  void CloseDevice();
  void Run();
  void HandleCommand(const std::string& command);
  void SendScan(Clock::time_point now);
  std::vector<uint32_t> ScanValues(const ScanRequest& request) const;
  uint32_t TimestampMs(Clock::time_point now) const;
  void Send(const std::string& data);
  void Reply(const std::string& echo, const std::string& status,
             const std::vector<std::string>& lines = {});
  void ResetState();
  bool WaitFor(double seconds);  // false if stopped meanwhile

  const UrgEmulatorOptions options_;
  serial::PseudoTerminal pty_;  // the device (shared with arcos_emulator)
  std::string slave_path_;
  mutable std::mutex mutex_;  // guards slave_path_ and the fault counters
  std::condition_variable wake_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> scans_sent_{0};
  std::atomic<int64_t> devices_created_{0};

  // Pending faults (guarded by mutex_).
  serial::PendingFaults faults_;

  // Sensor state (emulator thread only).
  bool scip2_ = true;
  bool time_adjust_ = false;  // after TM0, until TM2
  bool laser_on_ = false;
  bool streaming_ = false;
  ScanRequest stream_request_;
  std::string stream_command_;
  int remaining_scans_ = 0;
  int64_t scan_index_ = 0;
  Clock::time_point next_scan_;
  Clock::time_point boot_time_;
  Clock::time_point silent_until_;
  std::string input_;
};

}  // namespace urg
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_URG_URG_EMULATOR_H_
