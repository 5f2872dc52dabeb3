#ifndef BAYES_IMITATION_URG_URG_DRIVER_H_
#define BAYES_IMITATION_URG_URG_DRIVER_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/hal/range_device.h"
#include "bayes_imitation/urg/clock_sync.h"
#include "bayes_imitation/urg/scip_codec.h"
#include "bayes_imitation/urg/urg_session.h"

namespace bayes_imitation {
namespace urg {

// Driver settings; names follow urg_node's parameters where they apply.
struct UrgDriverOptions {
  std::string serial_port = "/dev/ttyACM0";
  int serial_baud = 115200;
  double angle_min_rad = -3.15;  // clamped to the sensor's first step
  double angle_max_rad = 3.15;   // clamped to the sensor's last step
  int cluster = 1;               // steps per reading, 1..99
  int skip = 0;                  // scans skipped between transmissions, 0..9
  double time_offset_s = 0.0;    // added to every stamp
  int error_limit = 4;           // more consecutive dropped scans than this: reconnect
  double read_timeout_s = 1.0;   // no reply or scan for this long: reconnect
  double reconnect_initial_s = 0.5;
  double reconnect_max_s = 4.0;  // the wait doubles up to this
};

// Checks the options; an empty string when they are valid, else what is wrong.
std::string ValidateOptions(const UrgDriverOptions& options);

// A full-resolution scan with its geometry, for ROS (SI units).
struct FullScan {
  double stamp_s = 0.0;  // system clock (s since epoch) of the scan, time_offset included
  uint32_t sensor_timestamp_ms = 0;
  double angle_min_rad = 0.0;  // angle of ranges_mm[0]
  double angle_max_rad = 0.0;  // angle of the last reading
  double angle_increment_rad = 0.0;
  double time_increment_s = 0.0;
  double scan_time_s = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<uint32_t> ranges_mm;  // values below range_min are URG error codes
};

// What the driver is doing.
enum class UrgDriverState { kStopped, kConnecting, kStreaming, kWaitingToReconnect };
const char* ToString(UrgDriverState state);

// Counters and device information, like urg_node's diagnostics.
struct UrgDiagnostics {
  UrgDriverState state = UrgDriverState::kStopped;
  std::string port;
  std::string last_error;  // most recent error message ("" if none yet)
  VersionInfo version;
  UrgParameters parameters;
  SensorState sensor_state;
  bool switched_from_scip1 = false;
  int64_t scans = 0;               // scans delivered
  int64_t dropped_checksum = 0;    // scans dropped for a bad checksum
  int64_t dropped_malformed = 0;   // scans dropped as garbled or truncated
  int64_t device_errors = 0;       // error statuses from the sensor
  int64_t timeouts = 0;
  int64_t io_errors = 0;           // read/write errors, device gone
  int64_t connects = 0;            // successful connections
  int64_t connect_failures = 0;
  int consecutive_errors = 0;
  double scan_rate_hz = 0.0;       // over the last few scans; 0 if fewer than two
  double seconds_since_last_scan = -1.0;  // -1 before the first scan
};

// The URG laser as a range device: connects, streams MD scans in a thread and
// reconnects with backoff after timeouts, unplugs and too many bad scans.
class UrgDriver : public RangeDeviceInterface {
 public:
  using ScanCallback = std::function<void(const FullScan&)>;

  // `on_scan` (optional) runs in the driver thread for every scan.
  explicit UrgDriver(UrgDriverOptions options, ScanCallback on_scan = {});
  ~UrgDriver() override;

  UrgDriver(const UrgDriver&) = delete;
  UrgDriver& operator=(const UrgDriver&) = delete;

  void Start();
  // Turns the laser off if connected and joins the thread.
  void Stop();

  // The latest scan resampled to the paper's 161 beams; time_s is seconds
  // since Start().
  std::optional<Scan> LatestScan() const override;
  UrgDiagnostics Diagnostics() const;

 private:
  void Run();
  // One connection: returns when it must be abandoned.
  UrgResult ConnectAndStream(bool* streamed);
  UrgResult Connect(UrgSession* session, SerialPort* port);
  void Deliver(const RawScan& raw);
  void CountError(const UrgResult& result);
  void SetState(UrgDriverState state);
  bool Wait(double seconds);

  const UrgDriverOptions options_;
  const ScanCallback on_scan_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::condition_variable wake_;
  double start_s_ = 0.0;

  // Driver thread only.
  ClockSync clock_;
  ScanRequest request_;
  bool have_version_ = false;

  mutable std::mutex mutex_;  // guards everything below
  UrgDiagnostics diagnostics_;
  std::optional<Scan> latest_;
  std::deque<std::chrono::steady_clock::time_point> recent_scans_;
};

}  // namespace urg
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_URG_URG_DRIVER_H_
