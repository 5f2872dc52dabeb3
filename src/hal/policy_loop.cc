#include "bayes_imitation/hal/policy_loop.h"

namespace bayes_imitation {

PolicyLoop::PolicyLoop(Session* session, const RangeDeviceInterface* laser, RobotBaseInterface* base)
    : session_(session), laser_(laser), base_(base) {}

std::optional<StepResult> PolicyLoop::Step(const std::optional<Velocities>& operator_command) {
  std::optional<Scan> scan = laser_->LatestScan();
  if (!scan || (last_scan_ && scan->time_s <= last_scan_->time_s)) return std::nullopt;
  last_scan_ = std::move(scan);
  StepInput input;
  input.scan = &*last_scan_;
  input.time_s = last_scan_->time_s;  // the device's clock (simulated time in the simulator)
  input.odometry = base_->GetPose();  // only models with NeedsOdometry() read it
  input.operator_command = operator_command;
  input.recorded = Velocities{base_->GetVel(), base_->GetRotVel()};
  const StepResult result = session_->Step(input);
  if (result.command) {
    base_->SetVel(result.command->trans_mm_s);
    base_->SetRotVel(result.command->rot_deg_s);
  }
  return result;
}

}  // namespace bayes_imitation
