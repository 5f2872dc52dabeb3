#ifndef BAYES_IMITATION_HAL_POLICY_LOOP_H_
#define BAYES_IMITATION_HAL_POLICY_LOOP_H_

#include <optional>

#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/hal/range_device.h"
#include "bayes_imitation/hal/robot_base.h"

namespace bayes_imitation {

// The paper's control loop against the HAL only, so the simulator and the
// real P3DX + URG are interchangeable: each new scan from the range device
// goes through Policy::Decide and the result is sent to the robot base with
// SetVel / SetRotVel. The step's context: the policy's own previous command
// and run clock, and the base's odometry only for a model that needs it
// (config); the paper's model never reads odometry.
class PolicyLoop {
 public:
  // The pointers must outlive the loop.
  PolicyLoop(Policy* policy, const RangeDeviceInterface* laser, RobotBaseInterface* base);

  // If the range device has a scan newer than the last one handled, decides
  // on it, commands the base and returns the decision; otherwise nullopt and
  // the base keeps its command.
  std::optional<PolicyDecision> Step();

  // The scan of the last decision.
  const std::optional<Scan>& last_scan() const { return last_scan_; }

 private:
  Policy* policy_;
  const RangeDeviceInterface* laser_;
  RobotBaseInterface* base_;
  std::optional<Scan> last_scan_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_HAL_POLICY_LOOP_H_
