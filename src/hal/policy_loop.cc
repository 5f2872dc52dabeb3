#include "bayes_imitation/hal/policy_loop.h"

namespace bayes_imitation {

PolicyLoop::PolicyLoop(Policy* policy, const RangeDeviceInterface* laser, RobotBaseInterface* base)
    : policy_(policy), laser_(laser), base_(base) {}

std::optional<PolicyDecision> PolicyLoop::Step() {
  std::optional<Scan> scan = laser_->LatestScan();
  if (!scan || (last_scan_ && scan->time_s <= last_scan_->time_s)) return std::nullopt;
  // The policy keeps the previous command and the run clock itself.
  std::optional<Pose2D> odometry;
  if (policy_->model().NeedsOdometry()) odometry = base_->GetPose();
  const PolicyDecision decision = policy_->Decide(*scan, odometry);
  base_->SetVel(decision.trans_mm_s);
  base_->SetRotVel(decision.rot_deg_s);
  last_scan_ = std::move(scan);
  return decision;
}

}  // namespace bayes_imitation
