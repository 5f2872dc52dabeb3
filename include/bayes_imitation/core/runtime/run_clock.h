#ifndef BAYES_IMITATION_CORE_RUNTIME_RUN_CLOCK_H_
#define BAYES_IMITATION_CORE_RUNTIME_RUN_CLOCK_H_

#include <optional>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/step_context.h"

namespace bayes_imitation {

// Steps further apart than this belong to different runs (docs/models.md,
// "the step context"): in run mode the node records only while the operator
// drives, so each takeover is a run of its own; in learn mode a pause of the
// drive is one. Scans come at 10 Hz, so a second is ten missed scans.
inline constexpr double kRunGapS = 1.0;

// The one definition of a run and of the step context's clock and previous
// action, shared by the runtime session (simulator, robot, teaching,
// evaluation), learning's segments and LogContext:
// - a step starts a new run when it is the first, its time goes backwards
//   (logs concatenated) or it comes more than gap_s after the step before;
// - run_time_s counts from the run's first step;
// - previous is the action in force when the step came (the last Act()
//   since the step before it, or before that), unset on a run's first step.
class RunClock {
 public:
  explicit RunClock(double gap_s = kRunGapS) : gap_s_(gap_s) {}

  // The context of a step at time_s with that odometry.
  StepContext Next(double time_s, const std::optional<Pose2D>& odometry = std::nullopt);
  // The action in force from now on (a step's command, an operator's
  // command between steps, a stop).
  void Act(const Velocities& action) { in_force_ = action; }

  // Whether the last Next() started a run.
  bool new_run() const { return new_run_; }
  double run_start_s() const { return run_start_s_; }
  double gap_s() const { return gap_s_; }

 private:
  double gap_s_;
  bool started_ = false;
  bool new_run_ = false;
  double run_start_s_ = 0.0;
  double last_s_ = 0.0;
  std::optional<Velocities> in_force_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_RUNTIME_RUN_CLOCK_H_
