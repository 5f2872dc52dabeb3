#ifndef BAYES_IMITATION_CORE_RUNTIME_VELOCITY_LIMITER_H_
#define BAYES_IMITATION_CORE_RUNTIME_VELOCITY_LIMITER_H_

namespace bayes_imitation {

// Speed and acceleration limits of a base in ARIA units. An acceleration
// <= 0 means "no limit" (the base ramps on its own).
struct VelocityLimits {
  double max_trans_mm_s = 1000.0;
  double max_rot_deg_s = 100.0;
  double trans_accel_mm_s2 = 300.0;  // |v| growing
  double trans_decel_mm_s2 = 600.0;  // |v| shrinking or changing sign
  double rot_accel_deg_s2 = 100.0;
  double rot_decel_deg_s2 = 100.0;
};

// Shapes a stream of velocity commands: clamps them to the maximum speeds and
// limits how fast each one may change between two commands, like ARIA's
// setTransAccel / setTransDecel. Keeps the last command it returned.
class VelocityLimiter {
 public:
  explicit VelocityLimiter(const VelocityLimits& limits);

  // The command to send `dt_s` seconds after the previous one so that it
  // moves towards (trans_mm_s, rot_deg_s) within the limits. A non-finite
  // target counts as 0 (stop); a negative or non-finite dt_s counts as 0.
  void Limit(double trans_mm_s, double rot_deg_s, double dt_s, double* out_trans_mm_s,
             double* out_rot_deg_s);
  // Only clamps to the maximum speeds (operator commands, which the base
  // ramps itself); the result becomes the last command.
  void Clamp(double trans_mm_s, double rot_deg_s, double* out_trans_mm_s, double* out_rot_deg_s);
  // The base was told to stop at once (safety stop): the last command is 0.
  void Reset();

  double last_trans_mm_s() const { return last_trans_mm_s_; }
  double last_rot_deg_s() const { return last_rot_deg_s_; }
  const VelocityLimits& limits() const { return limits_; }

 private:
  VelocityLimits limits_;
  double last_trans_mm_s_ = 0.0;
  double last_rot_deg_s_ = 0.0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_RUNTIME_VELOCITY_LIMITER_H_
