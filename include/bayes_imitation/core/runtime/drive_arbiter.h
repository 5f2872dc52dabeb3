#ifndef BAYES_IMITATION_CORE_RUNTIME_DRIVE_ARBITER_H_
#define BAYES_IMITATION_CORE_RUNTIME_DRIVE_ARBITER_H_

#include <optional>
#include <string>

namespace bayes_imitation {

// Who commands the base right now.
enum class Driver {
  kRobot,     // the learned policy drives
  kOperator,  // the operator took over (teleop commands are forwarded)
  kPaused,    // autonomy is paused and the operator is quiet: the robot stands
};

// "robot", "operator", "paused".
std::string ToString(Driver driver);

struct DriveArbiterOptions {
  // The policy may only drive while the last valid scan is at most this old.
  double scan_timeout_s = 0.5;
  // A takeover ends this long after the operator's last command; <= 0 means it
  // only ends by EndTakeover() (the resume key or service).
  double takeover_quiet_s = 2.0;
  // Start with autonomy paused (the robot waits for SetAutonomyEnabled(true)).
  bool start_paused = false;
};

// Decides who drives from the times of scans and operator commands: the run
// mode's takeover rule (an operator command takes over at once, autonomy
// resumes after a quiet time or on request), pause / resume, and the scan
// watchdog. Times are seconds on the session's clock (ROS time in the node,
// which may be the simulator's /clock); the watchdog also measures on a
// steady clock when given one, so a frozen simulated clock (a stalled
// simulator or bag) still stops the robot. No ROS, no I/O.
class DriveArbiter {
 public:
  explicit DriveArbiter(const DriveArbiterOptions& options);

  // An operator command arrived: the operator drives from now on.
  void OnOperatorCommand(double now_s);
  // A scan with a cell arrived (feeds the watchdog), at now_s on the
  // session's clock and steady_s on a steady clock, if there is one.
  void OnValidScan(double now_s, std::optional<double> steady_s = std::nullopt);
  // Pause (false) or resume (true) autonomy; resuming also ends a takeover,
  // so the robot drives on the next scan.
  void SetAutonomyEnabled(bool enabled);
  // Ends a takeover now (the resume key).
  void EndTakeover();

  Driver CurrentDriver(double now_s) const;
  // True when no valid scan came within scan_timeout_s on the session's
  // clock or, when steady_s is given, on the steady clock (or none ever
  // came): the robot must not move on its own.
  bool ScanWatchdogExpired(double now_s, std::optional<double> steady_s = std::nullopt) const;

  bool autonomy_enabled() const { return autonomy_enabled_; }
  const DriveArbiterOptions& options() const { return options_; }

 private:
  bool OperatorActive(double now_s) const;

  DriveArbiterOptions options_;
  bool autonomy_enabled_;
  std::optional<double> last_operator_command_s_;  // unset: no takeover in progress
  std::optional<double> last_valid_scan_s_;
  std::optional<double> last_valid_scan_steady_s_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_RUNTIME_DRIVE_ARBITER_H_
