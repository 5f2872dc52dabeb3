#ifndef BAYES_IMITATION_SIM_DIFF_DRIVE_H_
#define BAYES_IMITATION_SIM_DIFF_DRIVE_H_

#include "bayes_imitation/core/io/robot_params.h"

namespace bayes_imitation {
namespace sim {

// Translation (mm/s) and rotation (deg/s, counter-clockwise) velocities.
struct Twist2D {
  double trans_mm_s = 0.0;
  double rot_deg_s = 0.0;
};

// The P3DX motor controller's velocity profile (MobileSim's p3dx model):
// commands are clamped to the maxima and approached at most at the
// acceleration rate when speeding up and the deceleration rate when slowing
// down. Like flatland's diff drive, the simulator writes the result into the
// body's velocity every step.
class DiffDrive {
 public:
  explicit DiffDrive(const RobotParams& params);

  // Commanded velocities (ARIA setVel / setRotVel), clamped to the maxima.
  void SetCommand(const Twist2D& command);
  const Twist2D& command() const { return command_; }

  // Moves the wheel velocities towards the command over `dt_s` seconds and
  // returns them.
  const Twist2D& Step(double dt_s);
  const Twist2D& velocity() const { return velocity_; }

  // Stops at once (the robot was lifted and put down).
  void Reset();

 private:
  const RobotParams params_;
  Twist2D command_;
  Twist2D velocity_;
};

// One axis of the profile: from `current` towards `target` in `dt_s`, with
// `accel` while |v| grows (same sign) and `decel` while it shrinks or the
// sign flips. Exposed for tests.
double RampTowards(double current, double target, double accel, double decel, double dt_s);

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_DIFF_DRIVE_H_
