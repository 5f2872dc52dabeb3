#include "bayes_imitation/core/runtime/velocity_limiter.h"

#include <algorithm>
#include <cmath>

namespace bayes_imitation {
namespace {

double ClampAbs(double value, double max_abs) {
  if (!std::isfinite(value)) return 0.0;
  return std::clamp(value, -max_abs, max_abs);
}

// One axis: step from `current` towards `target`, at most accel * dt while the
// speed grows and decel * dt while it shrinks (a sign change shrinks first).
double Ramp(double current, double target, double accel, double decel, double dt_s) {
  const bool shrinking = std::abs(target) < std::abs(current) || target * current < 0.0;
  const double rate = shrinking ? decel : accel;
  if (rate <= 0.0) return target;
  const double max_step = rate * dt_s;
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

VelocityLimiter::VelocityLimiter(const VelocityLimits& limits) : limits_(limits) {}

void VelocityLimiter::Limit(double trans_mm_s, double rot_deg_s, double dt_s,
                            double* out_trans_mm_s, double* out_rot_deg_s) {
  if (!std::isfinite(dt_s) || dt_s < 0.0) dt_s = 0.0;
  const double trans = ClampAbs(trans_mm_s, limits_.max_trans_mm_s);
  const double rot = ClampAbs(rot_deg_s, limits_.max_rot_deg_s);
  last_trans_mm_s_ = Ramp(last_trans_mm_s_, trans, limits_.trans_accel_mm_s2,
                          limits_.trans_decel_mm_s2, dt_s);
  last_rot_deg_s_ =
      Ramp(last_rot_deg_s_, rot, limits_.rot_accel_deg_s2, limits_.rot_decel_deg_s2, dt_s);
  *out_trans_mm_s = last_trans_mm_s_;
  *out_rot_deg_s = last_rot_deg_s_;
}

void VelocityLimiter::Clamp(double trans_mm_s, double rot_deg_s, double* out_trans_mm_s,
                            double* out_rot_deg_s) {
  last_trans_mm_s_ = ClampAbs(trans_mm_s, limits_.max_trans_mm_s);
  last_rot_deg_s_ = ClampAbs(rot_deg_s, limits_.max_rot_deg_s);
  *out_trans_mm_s = last_trans_mm_s_;
  *out_rot_deg_s = last_rot_deg_s_;
}

void VelocityLimiter::Reset() {
  last_trans_mm_s_ = 0.0;
  last_rot_deg_s_ = 0.0;
}

}  // namespace bayes_imitation
