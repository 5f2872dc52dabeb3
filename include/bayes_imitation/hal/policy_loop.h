#ifndef BAYES_IMITATION_HAL_POLICY_LOOP_H_
#define BAYES_IMITATION_HAL_POLICY_LOOP_H_

#include <optional>

#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/hal/range_device.h"
#include "bayes_imitation/hal/robot_base.h"

namespace bayes_imitation {

// The paper's control loop against the HAL only, so the simulator and the
// real P3DX + URG are interchangeable: each new scan from the range device
// is one step of the runtime Session (on the device's clock, with the base's
// odometry and measured velocities), and the session's command is sent to
// the robot base with SetVel / SetRotVel.
class PolicyLoop {
 public:
  // The pointers must outlive the loop.
  PolicyLoop(Session* session, const RangeDeviceInterface* laser, RobotBaseInterface* base);

  // If the range device has a scan newer than the last one handled, steps
  // the session on it (with the operator's command at this scan, if any),
  // commands the base and returns the step; otherwise nullopt and the base
  // keeps its command.
  std::optional<StepResult> Step(const std::optional<Velocities>& operator_command = std::nullopt);

  // The scan of the last step.
  const std::optional<Scan>& last_scan() const { return last_scan_; }

 private:
  Session* session_;
  const RangeDeviceInterface* laser_;
  RobotBaseInterface* base_;
  std::optional<Scan> last_scan_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_HAL_POLICY_LOOP_H_
