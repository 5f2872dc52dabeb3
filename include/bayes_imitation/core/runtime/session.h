#ifndef BAYES_IMITATION_CORE_RUNTIME_SESSION_H_
#define BAYES_IMITATION_CORE_RUNTIME_SESSION_H_

#include <memory>
#include <optional>

#include "bayes_imitation/core/runtime/drive_arbiter.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/runtime/run_clock.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"
#include "bayes_imitation/core/runtime/velocity_limiter.h"

namespace bayes_imitation {

// Which steps the session hands to its recorder.
enum class RecordSteps {
  kOperator,  // only those the operator drives (run mode's corrections, teaching)
  kAll,       // every step (learn mode, simulate --log)
};

struct SessionOptions {
  DriveArbiterOptions arbiter;
  // Clamp and ramp of every command sent (the node's cmd_vel). Unset: the
  // commands go out as decided, for bases that ramp themselves as ARIA's do
  // (the simulator's diff drive, the P3-DX firmware).
  std::optional<VelocityLimits> limits;
  double gap_s = kRunGapS;  // see RunClock
  RecordSteps record = RecordSteps::kOperator;
};

// One step as the recorder gets it.
struct RecordedStep {
  const Scan& scan;
  double time_s;         // the session's clock
  StepContext context;   // as the policy saw it (the run's clock, previous action, odometry)
  Velocities velocities;  // the step's velocities (StepInput::recorded)
};

// Where recorded steps go: a scan log, a learner, teaching's snapshots.
class StepRecorderInterface {
 public:
  virtual ~StepRecorderInterface() = default;
  virtual void Record(const RecordedStep& step) = 0;
};

// What one step knows.
struct StepInput {
  const Scan* scan = nullptr;  // required
  // The session's clock (simulated seconds, ROS time): the run clock, the
  // takeover rule and the watchdog run on it.
  double time_s = 0.0;
  // A steady (wall) clock, when there is one: the watchdog also measures a
  // scan's age on it, so a frozen simulated clock still stops the robot.
  std::optional<double> steady_s;
  std::optional<Pose2D> odometry;
  // The operator's command at this step (a scripted or simulated teleop
  // that commands once per scan); asynchronous commands use
  // Session::OnOperatorCommand instead.
  std::optional<Velocities> operator_command;
  // The velocities a record of this step keeps (measured by the base);
  // unset: the command in force after the step.
  std::optional<Velocities> recorded;
};

// What the step decided.
struct StepResult {
  Driver driver = Driver::kOperator;
  StepContext context;
  std::optional<PolicyDecision> decision;  // set when the session has a policy
  // The command to send now; unset: the base keeps the one in force (the
  // operator drives and sent nothing new this step).
  std::optional<Velocities> command;
};

// The one runtime step: turns a scan (+ odometry, + the operator's command)
// into a decision and the command to send, the same way in the simulator's
// HAL loop, on the robot (imitation_node), in teaching and in evaluation.
// It owns the run clock and previous action (RunClock), the policy with its
// per-run tracker, the operator arbiter (takeover, pause, watchdog), the
// velocity limiter and an optional recorder. Without a policy the operator
// always drives (learn mode, demonstrations). No ROS, no I/O.
class Session {
 public:
  // `policy` may be null; `recorder` (may be null) must outlive the session.
  Session(std::unique_ptr<Policy> policy, const SessionOptions& options,
          StepRecorderInterface* recorder = nullptr);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // One step per scan, in time order. The policy decides on every scan
  // (its tracker follows the run whoever drives); the driver's command goes out.
  StepResult Step(const StepInput& input);
  // An operator command between steps (teleop): the operator takes over;
  // returns the command to send (clamped to the limits).
  Velocities OnOperatorCommand(const Velocities& command, double time_s);
  // A safety stop now (pause, shutdown): returns the zero command to send.
  Velocities Stop(double time_s);
  // The scan watchdog: true (and the session has stopped) when the robot
  // drives, moves and no valid scan came within the scan timeout on either
  // clock; the caller sends the zero command.
  bool WatchdogStop(double time_s, std::optional<double> steady_s);
  // Pause (false) or resume (true) autonomy; resuming ends a takeover.
  void SetAutonomyEnabled(bool enabled) { arbiter_.SetAutonomyEnabled(enabled); }

  Driver CurrentDriver(double time_s) const;
  // The command in force (the last one sent), zero before any.
  Velocities in_force() const { return in_force_; }
  const Policy* policy() const { return policy_.get(); }
  const SessionOptions& options() const { return options_; }

 private:
  Velocities Send(const Velocities& command, double time_s);

  std::unique_ptr<Policy> policy_;
  SessionOptions options_;
  StepRecorderInterface* recorder_;
  RunClock clock_;
  DriveArbiter arbiter_;
  std::optional<VelocityLimiter> limiter_;
  Velocities in_force_;
  std::optional<double> last_command_s_;  // when the last command was sent
  bool stopped_ = true;                   // the last command was zero (or none was sent)
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_RUNTIME_SESSION_H_
