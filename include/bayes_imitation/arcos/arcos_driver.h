#ifndef BAYES_IMITATION_ARCOS_ARCOS_DRIVER_H_
#define BAYES_IMITATION_ARCOS_ARCOS_DRIVER_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "bayes_imitation/arcos/arcos_codec.h"
#include "bayes_imitation/arcos/arcos_params.h"
#include "bayes_imitation/arcos/odometry.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/io/robot_params.h"
#include "bayes_imitation/hal/robot_base.h"

namespace bayes_imitation {
namespace serial {
class SerialPort;
}
namespace arcos {

// Driver settings (RosAria's names where they apply).
struct ArcosDriverOptions {
  std::string port = "/dev/ttyUSB0";
  int baud = 9600;                 // the robot boots at 9600
  double command_timeout_s = 0.6;  // no SetVel/SetRotVel for this long: command zero
  double pulse_period_s = 0.5;     // keep-alive (ARCOS stops after 2 s without one)
  double resend_period_s = 0.5;    // the command is sent again this often
  double sip_timeout_s = 1.0;      // no good SIP for this long: reconnect
  double sync_timeout_s = 1.0;     // wait for each SYNC reply
  double reconnect_initial_s = 0.25;
  double reconnect_max_s = 4.0;    // the wait doubles up to this
  bool enable_motors = true;       // ENABLE 1 after every OPEN
  // Limits sent with SETV / SETRV / SETA / SETRA after OPEN (0: leave the
  // firmware's own), and the clamp of every command.
  double max_vel_mm_s = 0.0;
  double max_rot_vel_deg_s = 0.0;
  double trans_accel_mm_s2 = 0.0;
  double trans_decel_mm_s2 = 0.0;
  double rot_accel_deg_s2 = 0.0;
  double rot_decel_deg_s2 = 0.0;
};

// The options with the robot file's limits (RobotParams) filled in.
ArcosDriverOptions WithRobotLimits(ArcosDriverOptions options, const RobotParams& robot);

// Checks the options; "" when valid, else what is wrong.
std::string ValidateOptions(const ArcosDriverOptions& options);

enum class ArcosDriverState { kStopped, kConnecting, kConnected, kWaitingToReconnect };
const char* ToString(ArcosDriverState state);

// What the robot last reported, in mm, mm/s, deg, deg/s, V.
struct ArcosStatus {
  ArcosDriverState state = ArcosDriverState::kStopped;
  std::string port;
  RobotIdentity identity;      // from the last SYNC2 reply
  Pose2D pose;                 // continuous odometry (odometry.h)
  double vel_mm_s = 0.0;
  double rot_vel_deg_s = 0.0;
  double left_vel_mm_s = 0.0;
  double right_vel_mm_s = 0.0;
  double battery_v = 0.0;
  bool motors_enabled = false;  // SIP flags bit 0
  bool moving = false;          // SIP type 0x33
  bool left_stalled = false;
  bool right_stalled = false;
  uint8_t front_bumpers = 0;    // bit i: bumper i pressed
  uint8_t rear_bumpers = 0;
  std::map<int, double> sonar_mm;  // latest range per transducer
  double commanded_vel_mm_s = 0.0;       // what the driver last sent
  double commanded_rot_vel_deg_s = 0.0;
  double stamp_s = 0.0;         // system clock of the last SIP (s since epoch)

  int64_t sips = 0;
  int64_t bad_checksum = 0;     // packets dropped for a bad checksum
  int64_t truncated = 0;        // packets dropped as cut short
  int64_t malformed = 0;        // good checksum, undecodable SIP
  int64_t skipped_bytes = 0;    // garbage between packets
  int64_t timeouts = 0;         // SIPs stopped coming
  int64_t io_errors = 0;        // device gone, write failures
  int64_t connects = 0;
  int64_t connect_failures = 0;
  int64_t already_open = 0;     // robot found open (SIPs during SYNC): closed first
  int64_t watchdog_stops = 0;   // command timed out: zero sent
  std::string last_error;
  double seconds_since_last_sip = -1.0;  // -1 before the first
  double last_reconnect_s = -1.0;  // from losing the link to the next first SIP
};

// A Pioneer base over ARCOS as the HAL's RobotBaseInterface: a thread that
// syncs, opens, enables the motors, sends the latest command (VEL + RVEL),
// pulses, decodes SIPs into odometry and reconnects with backoff after a
// timeout or unplug. No command given before a reconnect is ever sent after
// it, and none older than command_timeout_s.
class ArcosDriver : public RobotBaseInterface {
 public:
  // Runs in the driver thread after every SIP.
  using SipCallback = std::function<void(const ArcosStatus&)>;
  // Runs in the driver thread after every command packet written (VEL + RVEL):
  // for latency measurements.
  using SentCallback = std::function<void(double vel_mm_s, double rot_deg_s)>;

  ArcosDriver(ArcosDriverOptions options, ArcosParams params, SipCallback on_sip = {});
  ~ArcosDriver() override;
  ArcosDriver(const ArcosDriver&) = delete;
  ArcosDriver& operator=(const ArcosDriver&) = delete;

  void Start();
  // Sends zero, CLOSE, and joins the thread.
  void Stop();

  // RobotBaseInterface: the command goes out at once (the thread wakes up).
  void SetVel(double mm_per_s) override;
  void SetRotVel(double deg_per_s) override;
  // Both at once, one wake-up.
  void SetVelocities(double mm_per_s, double deg_per_s);
  double GetVel() const override;
  double GetRotVel() const override;
  Pose2D GetPose() const override;
  bool IsBumped() const override;
  bool IsStalled() const override;

  // ENABLE 1 / 0 now; remembered across reconnects.
  void EnableMotors(bool enable);
  // SETO and the odometry pose back to zero.
  void ResetOdometry();

  ArcosStatus Status() const;
  void set_sent_callback(SentCallback callback) { on_sent_ = std::move(callback); }

 private:
  using Clock = std::chrono::steady_clock;

  void Run();
  // One connection: returns its error ("" when stopped).
  std::string ConnectAndServe(bool* served);
  std::string Sync(serial::SerialPort* port);
  std::string Serve(serial::SerialPort* port, bool* served);
  bool HandlePacket(const std::string& data, Clock::time_point now);
  bool Send(serial::SerialPort* port, const std::string& packet, std::string* error);
  void Wake();
  bool Wait(double seconds);
  void SetState(ArcosDriverState state);
  void Fail(std::string message, int64_t ArcosStatus::*counter);

  const ArcosDriverOptions options_;
  const ArcosParams params_;
  const SipCallback on_sip_;
  SentCallback on_sent_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  int wake_pipe_[2] = {-1, -1};

  // Driver thread only.
  PacketFramer framer_;
  OdometryIntegrator odometry_;
  Clock::time_point link_lost_;
  bool link_was_lost_ = false;

  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable wake_;
  ArcosStatus status_;
  Clock::time_point last_sip_;
  bool have_sip_ = false;
  double want_vel_ = 0.0, want_rot_ = 0.0;
  Clock::time_point command_time_;   // when SetVel / SetRotVel last came
  bool have_command_ = false;
  bool want_motors_ = true;
  bool motors_request_ = false;      // an ENABLE must be sent
  bool seto_request_ = false;        // a SETO must be sent
};

}  // namespace arcos
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ARCOS_ARCOS_DRIVER_H_
