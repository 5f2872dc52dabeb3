#include "bayes_imitation/core/runtime/session.h"

#include <algorithm>
#include <utility>

namespace bayes_imitation {

Session::Session(std::unique_ptr<Policy> policy, const SessionOptions& options,
                 StepRecorderInterface* recorder)
    : policy_(std::move(policy)),
      options_(options),
      recorder_(recorder),
      clock_(options.gap_s),
      arbiter_(options.arbiter) {
  if (options_.limits) limiter_.emplace(*options_.limits);
}

Driver Session::CurrentDriver(double time_s) const {
  // Without a policy there is nothing else to drive.
  return policy_ ? arbiter_.CurrentDriver(time_s) : Driver::kOperator;
}

Velocities Session::Send(const Velocities& command, double time_s) {
  in_force_ = command;
  clock_.Act(command);
  last_command_s_ = time_s;
  stopped_ = command.trans_mm_s == 0.0 && command.rot_deg_s == 0.0;
  return command;
}

Velocities Session::Stop(double time_s) {
  if (limiter_) limiter_->Reset();
  return Send(Velocities{}, time_s);
}

Velocities Session::OnOperatorCommand(const Velocities& command, double time_s) {
  arbiter_.OnOperatorCommand(time_s);
  if (!limiter_) return Send(command, time_s);
  Velocities clamped;
  limiter_->Clamp(command.trans_mm_s, command.rot_deg_s, &clamped.trans_mm_s, &clamped.rot_deg_s);
  return Send(clamped, time_s);
}

StepResult Session::Step(const StepInput& input) {
  const Scan& scan = *input.scan;
  const double now = input.time_s;
  StepResult result;
  result.context = clock_.Next(now, input.odometry);
  if (input.operator_command) arbiter_.OnOperatorCommand(now);
  if (policy_) {
    result.decision = policy_->Decide(scan, result.context);
    if (result.decision->scan_cell) arbiter_.OnValidScan(now, input.steady_s);
  }
  result.driver = CurrentDriver(now);
  switch (result.driver) {
    case Driver::kPaused:
      result.command = Stop(now);
      break;
    case Driver::kRobot:
      if (result.decision->source == PolicyDecision::Source::kStopNoCell) {
        result.command = Stop(now);
      } else if (limiter_) {
        // Ramp towards the sample; dt is capped so a long stop allows no jump.
        double dt = options_.arbiter.scan_timeout_s;
        if (last_command_s_) dt = std::min(dt, now - *last_command_s_);
        Velocities limited;
        limiter_->Limit(result.decision->trans_mm_s, result.decision->rot_deg_s, dt,
                        &limited.trans_mm_s, &limited.rot_deg_s);
        result.command = Send(limited, now);
      } else {
        result.command = Send({result.decision->trans_mm_s, result.decision->rot_deg_s}, now);
      }
      break;
    case Driver::kOperator:
      if (input.operator_command) {
        if (limiter_) {
          Velocities clamped;
          limiter_->Clamp(input.operator_command->trans_mm_s, input.operator_command->rot_deg_s,
                          &clamped.trans_mm_s, &clamped.rot_deg_s);
          result.command = Send(clamped, now);
        } else {
          result.command = Send(*input.operator_command, now);
        }
      }
      break;
  }
  const bool record = options_.record == RecordSteps::kAll || result.driver == Driver::kOperator;
  if (recorder_ && record) {
    recorder_->Record({scan, now, result.context, input.recorded ? *input.recorded : in_force_});
  }
  return result;
}

bool Session::WatchdogStop(double time_s, std::optional<double> steady_s) {
  if (stopped_ || CurrentDriver(time_s) != Driver::kRobot) return false;
  if (!arbiter_.ScanWatchdogExpired(time_s, steady_s)) return false;
  Stop(time_s);
  return true;
}

}  // namespace bayes_imitation
