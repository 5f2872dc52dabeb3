#include "bayes_imitation/sim/diff_drive.h"

#include <algorithm>
#include <cmath>

namespace bayes_imitation {
namespace sim {

double RampTowards(double current, double target, double accel, double decel, double dt_s) {
  if (current == target) return target;
  // Speeding up means moving away from zero without crossing it.
  const bool speeding_up = (current >= 0 && target > current) || (current <= 0 && target < current);
  if (speeding_up) {
    const double step = accel * dt_s;
    return target > current ? std::min(target, current + step) : std::max(target, current - step);
  }
  // Slowing down (possibly through zero): decelerate to zero, then the rest of
  // the step accelerates the other way.
  const double step = decel * dt_s;
  const bool crosses_zero = (current > 0 && target < 0) || (current < 0 && target > 0);
  if (!crosses_zero || std::abs(current) > step) {
    return target > current ? std::min(target, current + step) : std::max(target, current - step);
  }
  const double rest_s = dt_s - std::abs(current) / decel;
  const double after = accel * rest_s;
  return target > 0 ? std::min(target, after) : std::max(target, -after);
}

DiffDrive::DiffDrive(const RobotParams& params) : params_(params) {}

void DiffDrive::SetCommand(const Twist2D& command) {
  const auto clamp = [](double v, double max) { return std::isfinite(v) ? std::clamp(v, -max, max) : 0.0; };
  command_.trans_mm_s = clamp(command.trans_mm_s, params_.max_trans_mm_s);
  command_.rot_deg_s = clamp(command.rot_deg_s, params_.max_rot_deg_s);
}

const Twist2D& DiffDrive::Step(double dt_s) {
  velocity_.trans_mm_s = RampTowards(velocity_.trans_mm_s, command_.trans_mm_s,
                                     params_.trans_accel_mm_s2, params_.trans_decel_mm_s2, dt_s);
  velocity_.rot_deg_s = RampTowards(velocity_.rot_deg_s, command_.rot_deg_s,
                                    params_.rot_accel_deg_s2, params_.rot_decel_deg_s2, dt_s);
  return velocity_;
}

void DiffDrive::Reset() {
  command_ = Twist2D();
  velocity_ = Twist2D();
}

}  // namespace sim
}  // namespace bayes_imitation
