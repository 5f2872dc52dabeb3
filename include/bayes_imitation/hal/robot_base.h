#ifndef BAYES_IMITATION_HAL_ROBOT_BASE_H_
#define BAYES_IMITATION_HAL_ROBOT_BASE_H_

#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {

// A differential robot base, shaped like ARIA's ArRobot: commands in mm/s and
// deg/s (ARIA setVel / setRotVel), state read back separately (ros_control's
// read/write split). Implemented by the Box2D simulator and real hardware.
class RobotBaseInterface {
 public:
  virtual ~RobotBaseInterface() = default;

  // Commanded translation velocity, mm/s (ARIA setVel).
  virtual void SetVel(double mm_per_s) = 0;
  // Commanded rotation velocity, deg/s, counter-clockwise positive (ARIA setRotVel).
  virtual void SetRotVel(double deg_per_s) = 0;

  // Measured translation velocity, mm/s (ARIA getVel).
  virtual double GetVel() const = 0;
  // Measured rotation velocity, deg/s (ARIA getRotVel).
  virtual double GetRotVel() const = 0;
  // Odometry pose (never used for control; stored in logs for plots).
  virtual Pose2D GetPose() const = 0;
  // True while the body touches a wall or obstacle.
  virtual bool IsBumped() const = 0;
  // True when the wheels are commanded but the body does not move.
  virtual bool IsStalled() const = 0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_HAL_ROBOT_BASE_H_
