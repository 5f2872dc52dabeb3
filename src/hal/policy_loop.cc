#include "bayes_imitation/hal/policy_loop.h"

namespace bayes_imitation {

PolicyLoop::PolicyLoop(Policy* policy, const RangeDeviceInterface* laser, RobotBaseInterface* base)
    : policy_(policy), laser_(laser), base_(base) {}

std::optional<PolicyDecision> PolicyLoop::Step() {
  std::optional<Scan> scan = laser_->LatestScan();
  if (!scan || (last_scan_ && scan->time_s <= last_scan_->time_s)) return std::nullopt;
  if (!last_scan_) first_scan_s_ = scan->time_s;
  StepContext context;
  if (policy_->model().NeedsOdometry()) context.odometry = base_->GetPose();
  context.previous = last_command_;
  context.run_time_s = scan->time_s - first_scan_s_;
  const PolicyDecision decision = policy_->Decide(*scan, context);
  base_->SetVel(decision.trans_mm_s);
  base_->SetRotVel(decision.rot_deg_s);
  last_command_ = Velocities{decision.trans_mm_s, decision.rot_deg_s};
  last_scan_ = std::move(scan);
  return decision;
}

}  // namespace bayes_imitation
